//! The outside of the room's bounds as a solid: a clockwise box whose "interior", on the left
//! of each edge, is the outside. Its boundary is a polygon's ([`super::polygon`]); only
//! containment differs, and it hides nothing (it is not convex).

use super::local::{Ray, Wedge};
use super::polygon::Polygon;
use super::solid::{Entry, Feature, LocalQuery, MotionQuery, OcclusionQuery, PointQuery};
use crate::geom::{Aabb, P2};

#[derive(Clone, Copy)]
pub(crate) struct Outside<'a>(pub(crate) &'a [P2], pub(crate) &'a Aabb);

impl MotionQuery for Outside<'_> {
    #[inline]
    fn first_entry(&self, p: P2, q: P2, seg_side: Option<i32>) -> Option<Entry> {
        Polygon(self.0, None).first_entry(p, q, seg_side)
    }
    #[inline]
    fn stays_out(&self, _p: P2, f: Feature, x: P2) -> bool {
        Polygon(self.0, None).stays_out_with(f, x, |c| self.contains_strictly(c))
    }
}

impl LocalQuery for Outside<'_> {
    fn rays_at(&self, si: usize, x: P2, hint: Option<Feature>, rays: &mut Vec<Ray>, wedges: &mut Vec<Wedge>) {
        Polygon(self.0, None).rays_at(si, x, hint, rays, wedges)
    }
    fn feature_at(&self, x: P2) -> Feature {
        Polygon(self.0, None).feature_at(x)
    }
    fn tangent(&self, f: Feature) -> (P2, bool) {
        Polygon(self.0, None).tangent(f)
    }
}

impl PointQuery for Outside<'_> {
    #[inline]
    fn contains_strictly(&self, c: P2) -> bool {
        !self.1.contains(c)
    }
}

impl OcclusionQuery for Outside<'_> {
    #[inline]
    fn facing_chain(&self, _x: P2, _out: &mut Vec<P2>, _max: usize) -> bool {
        false
    }
}
