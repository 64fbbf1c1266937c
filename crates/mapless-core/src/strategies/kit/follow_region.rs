//! Following a rectangle's boundary into a box (Oriented-Room-Find Step 1).

use super::framed_robot::{FramedRobot, MoveEnd};
use super::halt::{fail, HaltOr};
use crate::geom::Aabb;
use crate::motion::{Side, Until};


/// How [`follow_to_region`] ended.
#[derive(Clone, Debug, PartialEq)]
pub enum RegionEnd {
    /// The robot stands on the boundary, inside the closed box.
    Inside,
    /// The touched rectangle contains the whole box (its boundary never enters it).
    Contains,
}

/// Follow the touched rectangle's boundary to a point in the closed box `r` (Oriented-Room-Find
/// Step 1: "follow the obstacle boundary to a point in the desired region"). The robot starts
/// on `side`; if it finds itself walking away beyond the box's far x (below it) or far y (to its
/// west), it turns back once. Five corners without entering the box: the rectangle contains it.
pub fn follow_to_region(nav: &mut FramedRobot, side: Side, r: Aabb) -> HaltOr<RegionEnd> {
    // Every comparison is exact: the robot stands on an axis-parallel edge (its coordinate
    // across the edge is the edge's own) or stopped on one of the box's coordinates (the
    // world's `Until::X/Y` on an axis-parallel piece stops exactly there).
    let mut side = side;
    let mut corners = 0;
    let mut turned = false;
    for _ in 0..64 {
        let p = nav.pos();
        let inside = p.x >= r.min.x && p.x <= r.max.x && p.y >= r.min.y && p.y <= r.max.y;
        if inside {
            return Ok(RegionEnd::Inside);
        }
        if p.x >= r.max.x && p.y >= r.max.y {
            // A boundary point of a rectangle that contains r.min lies north-east of r.max:
            // the rectangle contains r.max too. Tie: r.max on the rectangle's boundary (its
            // north or east edge) puts p on r.max's row or column, on that edge: the robot
            // walks to r.max along it (a blocked first step means r.max is inside).
            if p.x == r.max.x || p.y == r.max.y {
                if let MoveEnd::Arrived = nav.move_to(r.max)? {
                    return Ok(RegionEnd::Inside);
                }
                if nav.pos() != p {
                    return fail("follow to region: blocked part way to the box's corner along an edge");
                }
            }
            return Ok(RegionEnd::Contains);
        }
        if !turned && ((p.x >= r.max.x && p.y < r.min.y) || (p.y >= r.max.y && p.x < r.min.x)) {
            side = side.flip();
            turned = true;
            corners = 0;
        }
        if corners >= 5 {
            return Ok(RegionEnd::Contains);
        }
        let conds = [Until::X(r.min.x), Until::X(r.max.x), Until::Y(r.min.y), Until::Y(r.max.y), Until::Corner];
        let i = nav.follow(side, &conds)?;
        if i == 4 {
            corners += 1;
        }
    }
    fail("follow to region: did not converge")
}
