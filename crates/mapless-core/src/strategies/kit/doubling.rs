//! The doubling walk to a corner (§5, after Baeza-Yates, Culberson and Rawlins).

use super::frame::Compass;
use super::framed_robot::{side_toward, FramedRobot};
use super::halt::{fail, Halt, HaltOr};
use crate::motion::{Side, Until};


/// A corner found by the doubling walk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corner {
    /// Which way along the edge it lies from the start point.
    pub dir: Compass,
    /// Its distance from the start point.
    pub dist: f64,
    /// The side the robot followed to get there (continuing on it turns the corner).
    pub side: Side,
}

/// Baeza-Yates, Culberson and Rawlins' doubling walk to a corner of the edge the robot
/// touches (§5): walk 1 unit one way, turn back and walk 2 past the start, then 4 past it the
/// first way, ..., 2^(i−1) past it on the i-th leg, until a corner is reached; at most 9d + 2
/// for a nearest corner at distance d. `first` is the way of the first leg (it must lie along
/// the edge). `caps` bound the exploration in the `first` and the opposite direction: once both
/// sides are explored to their caps without a corner, it returns `None` (the robot stands at the
/// cap of the last leg). With infinite caps it always finds a corner of a bounded edge.
///
/// Choice: the paper's optional "walk an equal distance the other way to make sure this corner
/// is the nearest" is not done: every caller needs *a* corner within a constant factor of the
/// nearest (Rule 1 needs one closer than τ; the brute-force path needs one within O(d)).
pub fn doubling_corner(nav: &mut FramedRobot, first: Compass, caps: [f64; 2]) -> HaltOr<Option<Corner>> {
    let mut walk = Doubling::new(nav.pos(), first);
    doubling_resume(nav, &mut walk, caps)
}

/// A doubling walk that can be resumed with larger caps: its origin (where it started), the two
/// ways (`first`, then the opposite), how far each is explored without a corner, and the next
/// leg. Resuming it is the same walk as one started with the larger caps, so a robot that learns
/// between two calls that it needs to look further (wall-sweep's window doubling at one
/// obstacle, §5) pays for one doubling walk, not one per call.
#[derive(Clone, Debug)]
pub struct Doubling {
    pub origin: crate::geom::P2,
    pub dirs: [Compass; 2],
    explored: [f64; 2],
    r: f64,
    i: usize,
}

impl Doubling {
    pub fn new(origin: crate::geom::P2, first: Compass) -> Doubling {
        Doubling { origin, dirs: [first, first.opp()], explored: [0.0, 0.0], r: 1.0, i: 0 }
    }
}

/// [`doubling_corner`] on a walk that may already have run (its caps only grow).
pub fn doubling_resume(nav: &mut FramedRobot, walk: &mut Doubling, caps: [f64; 2]) -> HaltOr<Option<Corner>> {
    let first = walk.dirs[0];
    let f = match nav.feel()? {
        Some(f) => f,
        None => return fail("doubling walk: not touching an obstacle"),
    };
    if walk.i == 0 && f.tangent.dot(first.v()).abs() < 0.5 {
        return fail("doubling walk: the first direction does not run along the touched edge");
    }
    let p = walk.origin;
    let dirs = walk.dirs;
    loop {
        if walk.explored[0] >= caps[0] && walk.explored[1] >= caps[1] {
            return Ok(None);
        }
        let k = walk.i % 2;
        let d = dirs[k];
        let reach = walk.r.min(caps[k]);
        if reach > walk.explored[k] {
            let f = nav.feel()?.ok_or_else(|| Halt::Failed("doubling walk: lost contact".into()))?;
            let side = side_toward(&f, d);
            let c = d.coord(p) + reach;
            let met = nav.follow(side, &[Until::Corner, d.until(c)])?;
            // Tie: a corner exactly at the leg's end meets both conditions at once. The robot
            // is at a corner iff the way across the edge, towards the obstacle's side, is free
            // (it then runs along the next edge; mid-edge it enters the obstacle).
            let at_corner = met == 0 || nav.feel()?.map_or(false, |f| f.at_corner) || nav.free_along(towards_obstacle(d, side));
            if at_corner {
                let dist = (d.coord(nav.pos()) - d.coord(p)).abs();
                return Ok(Some(Corner { dir: d, dist, side }));
            }
            walk.explored[k] = reach;
        }
        walk.i += 1;
        walk.r *= 2.0;
        if walk.i > 2200 {
            return fail("doubling walk: no corner found (unbounded edge?)");
        }
    }
}

/// The direction from the robot across the boundary into the obstacle, walking in `d` with the
/// obstacle on `side` (local frame: Left is counter-clockwise of `d`).
pub fn towards_obstacle(d: Compass, side: Side) -> Compass {
    let ccw = match d {
        Compass::E => Compass::N,
        Compass::N => Compass::W,
        Compass::W => Compass::S,
        Compass::S => Compass::E,
    };
    if side == Side::Left {
        ccw
    } else {
        ccw.opp()
    }
}
