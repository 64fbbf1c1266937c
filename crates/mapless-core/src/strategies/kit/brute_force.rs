//! The brute-force ⟨a⟩ path of §3 (tactile: §5).

use super::doubling::doubling_corner;
use super::frame::Compass;
use super::framed_robot::{side_toward, FramedRobot, MoveEnd};
use super::halt::{fail, HaltOr};
use crate::motion::Until;


/// How a brute-force path ended.
#[derive(Clone, Debug, PartialEq)]
pub enum BruteEnd {
    /// At the goal coordinate.
    Arrived,
    /// Blocked by an obstacle that covers the goal point (the robot is on its boundary).
    Covered,
}

/// A brute-force ⟨a⟩ path (§3): "travels due east, going around obstacles in its way along the
/// shorter direction, but otherwise maintaining a constant y coordinate", until the coordinate
/// along `a` equals `goal`, or an obstacle containing the goal point is met.
///
/// Vision: the shorter way is read off the obstacle (nearer corner). Tactile (§5): the
/// doubling walk finds a corner; the robot then walks the edge beyond it and stops if that
/// edge passes the goal coordinate (the obstacle contains the goal point).
pub fn brute_force(nav: &mut FramedRobot, a: Compass, goal: f64) -> HaltOr<BruteEnd> {
    let mut guard = 0;
    loop {
        guard += 1;
        if guard > 1_000_000 {
            return fail("brute-force path: too many steps");
        }
        let p = nav.pos();
        if a.coord(p) >= goal {
            return Ok(BruteEnd::Arrived);
        }
        let q = a.with_coord(p, goal);
        let f = match nav.move_to(q)? {
            MoveEnd::Arrived => return Ok(BruteEnd::Arrived),
            MoveEnd::Contact(f) => f,
        };
        // Tie: a contact exactly at the goal coordinate (the goal point on the obstacle's near
        // edge; contacts on axis-parallel edges are exact) is arrival, not "covered".
        if a.coord(nav.pos()) >= goal {
            return Ok(BruteEnd::Arrived);
        }
        let [u, d] = a.perp();
        let line = u.coord(nav.pos()); // the constant coordinate, read along u
        match &f.rect {
            Some(rect) => {
                if a.far(rect) > goal {
                    return Ok(BruteEnd::Covered);
                }
                let du = u.far(rect) - line;
                let dd = d.far(rect) + line; // d.coord = -u.coord
                let via = if du <= dd { u } else { d };
                nav.follow(side_toward(&f, via), &[u.until(line)])?;
            }
            None => {
                let c = match doubling_corner(nav, u, [f64::INFINITY, f64::INFINITY])? {
                    Some(c) => c,
                    None => return fail("brute-force path: no corner"),
                };
                let met = nav.follow(c.side, &[Until::Corner, a.until(goal)])?;
                // Tie: the far corner exactly at the goal coordinate puts the goal point on the
                // far edge, not inside: the way back towards the line is then free (it runs
                // along that edge), and the robot goes back to the line as at any corner.
                let back = if u.coord(nav.pos()) < line { u } else { d };
                if met == 1 && !nav.free_along(back) {
                    return Ok(BruteEnd::Covered);
                }
                nav.follow(c.side, &[u.until(line)])?;
            }
        }
    }
}
