//! Following a rectangle's boundary into a box (Oriented-Room-Find Step 1).

use super::framed_robot::{tol_at, FramedRobot};
use super::halt::{fail, HaltOr};
use crate::geom::Aabb;
use crate::world::{Side, Until};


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
    let mut side = side;
    let mut corners = 0;
    let mut turned = false;
    for _ in 0..64 {
        let p = nav.pos();
        let t = tol_at(p);
        let inside = p.x >= r.min.x - t && p.x <= r.max.x + t && p.y >= r.min.y - t && p.y <= r.max.y + t;
        if inside {
            return Ok(RegionEnd::Inside);
        }
        if p.x >= r.max.x - t && p.y >= r.max.y - t {
            // A boundary point of a rectangle that contains r.min lies north-east of r.max:
            // the rectangle contains r.max too.
            return Ok(RegionEnd::Contains);
        }
        if !turned && ((p.x >= r.max.x - t && p.y < r.min.y) || (p.y >= r.max.y - t && p.x < r.min.x)) {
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
