//! The greedy ⟨a, b⟩ path of §3.

use super::frame::Compass;
use super::framed_robot::{side_toward, FramedRobot, MoveEnd};
use super::halt::{fail, HaltOr};
use super::polyline::{first_hit, nearest_seg};
use crate::geom::P2;
use crate::motion::{Heading, Until};

/// Where a greedy path stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum GreedyEnd {
    /// The coordinate along the first direction reached its limit.
    ALimit,
    /// The coordinate along the second direction reached its limit.
    BLimit,
    /// The path met the given polyline, on its segment `seg`.
    Path { seg: usize },
}

/// Limits of a greedy path: coordinates along the two directions at which it stops, and a
/// known polyline at which it stops (Step 3 of Oriented-Room-Find).
#[derive(Clone, Copy, Debug, Default)]
pub struct Limits<'p> {
    pub a: Option<f64>,
    pub b: Option<f64>,
    pub path: Option<&'p [P2]>,
    /// How far to aim a motion along `a` when `a` has no limit (the world's target stops it).
    pub far: f64,
}

#[derive(Clone, Debug)]
pub struct GreedyRun {
    pub end: GreedyEnd,
    /// The path walked, from where the greedy path started to where it stopped (local).
    pub points: Vec<P2>,
    /// No straight motion of positive length through free space, and no contact but the one at
    /// its start: the whole path ran along the border of the obstacle the robot touched at its
    /// start (Step 3's "followed the border of a single obstacle").
    pub border_only: bool,
}

fn path_cond(nav: &FramedRobot, d: Compass, path: Option<&[P2]>, reach: f64) -> Option<(Until, f64)> {
    let p = nav.pos();
    let path = path?;
    let q = d.with_coord(p, d.coord(p) + reach);
    first_hit(p, q, path, 0.0).map(|(_, _, h)| (d.until(d.coord(h)), d.coord(h)))
}

/// A greedy ⟨a, b⟩ path (§3: "travels in the first direction if possible and otherwise the
/// second"). Precisely: move in direction `a`; on contact the obstacle blocks `a`, so slide
/// along it in direction `b` (keeping it on the side that walks `b`) until `a` opens at its
/// corner; then walk along the obstacle's next edge in direction `a` to its far corner, and
/// move on in direction `a` through free space. Stops at the limits or at the polyline. Under
/// the paper's squeeze model (§1.1) sliding along one obstacle never runs into another, so a
/// greedy path never gets stuck. It is monotone (§3: "a greedy path is always monotone").
pub fn greedy(nav: &mut FramedRobot, a: Compass, b: Compass, lim: Limits) -> HaltOr<GreedyRun> {
    let k0 = nav.trace_len();
    let mut border_only = true;
    let mut guard = 0u64;
    let far = if lim.far > 0.0 { lim.far } else { 1e6 };
    let end = 'outer: loop {
        guard += 1;
        if guard > 1_000_000 {
            return fail("greedy path: too many steps");
        }
        let p = nav.pos();
        if let Some(path) = lim.path {
            if let Some((_, k, _)) = first_hit(p, p, path, 0.0) {
                break GreedyEnd::Path { seg: k };
            }
        }
        if lim.a.map_or(false, |al| a.coord(p) >= al) {
            break GreedyEnd::ALimit;
        }
        if lim.b.map_or(false, |bl| b.coord(p) >= bl) {
            break GreedyEnd::BLimit;
        }
        let mut q = match lim.a {
            Some(al) => a.with_coord(p, al),
            None => a.with_coord(p, a.coord(p) + far),
        };
        let mut hit = None;
        if let Some(path) = lim.path {
            if let Some((_, k, h)) = first_hit(p, q, path, 0.0) {
                q = a.with_coord(p, a.coord(h));
                hit = Some(k);
            }
        }
        let first_motion = guard == 1;
        match nav.move_to(q)? {
            MoveEnd::Arrived => {
                if nav.pos() != p {
                    border_only = false;
                }
                if let Some(k) = hit {
                    break GreedyEnd::Path { seg: k };
                }
            }
            MoveEnd::Contact(f) => {
                // A contact after the first motion is another obstacle, even when the motion has
                // length 0: the motion leaves the previous rectangle at its far corner in
                // direction a, so it cannot meet that rectangle again; a zero-length block there
                // is a neighbour touching it (squeeze, §1.1), and the path no longer runs along
                // the border of a single obstacle.
                if nav.pos() != p || !first_motion {
                    border_only = false;
                }
                if let Some(k) = hit {
                    if nav.pos() == q {
                        break GreedyEnd::Path { seg: k };
                    }
                }
                // Slide along the obstacle in direction b until direction a opens.
                let side = side_toward(&f, b);
                let reach_b = lim.b.map_or(far, |bl| bl - b.coord(nav.pos()));
                let mut conds = vec![Until::Opens(Heading::Dir(a.v())), Until::Corner];
                if let Some(bl) = lim.b {
                    conds.push(b.until(bl));
                }
                let pc = path_cond(nav, b, lim.path, reach_b.max(0.0));
                if let Some((u, _)) = pc {
                    conds.push(u);
                }
                let i = nav.follow(side, &conds)?;
                if i == 1 {
                    // A corner where a does not open: not an oriented rectangle.
                    return fail("greedy path: a corner where the first direction stays blocked (not an oriented rectangle?)");
                }
                if i >= 2 {
                    if lim.b.is_some() && i == 2 {
                        break GreedyEnd::BLimit;
                    }
                    break GreedyEnd::Path { seg: nearest_seg(lim.path.unwrap(), nav.pos()) };
                }
                // At the corner: walk the obstacle's next edge in direction a to its far corner.
                let reach_a = lim.a.map_or(far, |al| al - a.coord(nav.pos()));
                let mut conds = vec![Until::Corner];
                if let Some(al) = lim.a {
                    conds.push(a.until(al));
                }
                let pc = path_cond(nav, a, lim.path, reach_a.max(0.0));
                if let Some((u, _)) = pc {
                    conds.push(u);
                }
                let i = nav.follow(side, &conds)?;
                if i == 0 {
                    continue 'outer;
                }
                if lim.a.is_some() && i == 1 {
                    break GreedyEnd::ALimit;
                }
                break GreedyEnd::Path { seg: nearest_seg(lim.path.unwrap(), nav.pos()) };
            }
        }
    };
    let mut points = nav.trace_from(k0.saturating_sub(1));
    if points.is_empty() {
        points.push(nav.pos());
    }
    Ok(GreedyRun { end, points, border_only })
}
