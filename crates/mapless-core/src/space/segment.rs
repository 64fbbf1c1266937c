//! A zero-width wall a–b: no interior, two sides. Its two "edges" are a→b (edge 0) and b→a
//! (edge 1); a mover on the wall is on the right of the edge it is on.

use super::local::{wall_local, Ray, WallLocal, Wedge};
use super::solid::{Entry, Feature, LocalQuery, MotionQuery, OcclusionQuery, PointQuery};
use crate::geom::{crossing_param, on_segment, orient, orient_i, Orientation, P2};

#[derive(Clone, Copy)]
pub(crate) struct Segment(pub(crate) P2, pub(crate) P2);

impl MotionQuery for Segment {
    #[inline]
    fn first_entry(&self, p: P2, q: P2, seg_side: Option<i32>) -> Option<Entry> {
        let Segment(a, b) = *self;
        let sp = orient_i(a, b, p);
        if sp == 0 {
            return match seg_side {
                Some(side) if on_segment(a, b, p) && p != a && p != b => {
                    // On the wall itself: moving to the other side (or along into its line
                    // from the robot's side) is a crossing at once.
                    let sq = orient_i(a, b, q);
                    if sq == -side {
                        Some(Entry { t: 0.0, feature: Feature::Edge(if side < 0 { 0 } else { 1 }), exact: Some(p) })
                    } else {
                        None
                    }
                }
                _ => None,
            };
        }
        let oa = orient_i(p, q, a);
        let ob = orient_i(p, q, b);
        if oa * ob < 0 {
            let sq = orient_i(a, b, q);
            if sq == 0 || sq == -sp {
                let t = crossing_param(p, q, a, b);
                // Robot is on the right of the edge it faces: sp < 0 → edge a→b (0).
                return Some(Entry { t, feature: Feature::Edge(if sp < 0 { 0 } else { 1 }), exact: None });
            }
        }
        None
    }
    #[inline]
    fn stays_out(&self, p: P2, _f: Feature, x: P2) -> bool {
        orient(self.0, self.1, x) == orient(self.0, self.1, p)
    }
}

impl LocalQuery for Segment {
    fn rays_at(&self, si: usize, x: P2, hint: Option<Feature>, rays: &mut Vec<Ray>, _wedges: &mut Vec<Wedge>) {
        let Segment(a, b) = *self;
        match wall_local(a, b, x) {
            Some(WallLocal::End { other }) => rays.push(Ray::wall(si, x, other)),
            Some(WallLocal::Interior) => {
                rays.push(Ray::wall(si, b, a));
                rays.push(Ray::wall(si, a, b));
            }
            // A rounded point a hair off the wall, known to be on it.
            None if matches!(hint, Some(Feature::Edge(_))) => {
                rays.push(Ray::wall(si, b, a));
                rays.push(Ray::wall(si, a, b));
            }
            None => {}
        }
    }
    fn feature_at(&self, x: P2) -> Feature {
        if x == self.0 {
            Feature::Vertex(0)
        } else if x == self.1 {
            Feature::Vertex(1)
        } else {
            // On the wall with no history: either side (edge 2 means "not known").
            Feature::Edge(2)
        }
    }
    fn tangent(&self, f: Feature) -> (P2, bool) {
        let v = [self.0, self.1];
        match f {
            Feature::Edge(e) => {
                let (a, b) = if e != 1 { (v[0], v[1]) } else { (v[1], v[0]) };
                (b.sub(a).unit(), false)
            }
            Feature::Vertex(k) => (v[1 - k.min(1)].sub(v[k.min(1)]).unit(), true),
        }
    }
}

impl PointQuery for Segment {
    #[inline]
    fn contains_strictly(&self, _c: P2) -> bool {
        false
    }
}

impl OcclusionQuery for Segment {
    #[inline]
    fn facing_chain(&self, x: P2, out: &mut Vec<P2>, _max: usize) -> bool {
        let Segment(a, b) = *self;
        match orient(x, a, b) {
            Orientation::Cw => out.extend([a, b]),
            Orientation::Ccw => out.extend([b, a]),
            Orientation::Collinear => return false,
        }
        true
    }
}
