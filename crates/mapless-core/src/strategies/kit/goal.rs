//! Where the robot heads: the goal point and heading for a point or wall target, and the choice of
//! side at an obstacle (vision: the shorter way round a known outline; tactile: the smaller turn).

use crate::geom::{orient_i, P2};
use crate::robot::Robot;
use crate::scene::Target;
use crate::sensor::KnownObstacle;
use crate::motion::{Heading, Side};

/// The point the robot heads for: the target point, or the foot of the perpendicular from `from`
/// on the target wall.
pub fn goal_point(robot: &Robot, from: P2) -> P2 {
    match robot.target() {
        Target::Point(t) => crate::geom::p2(t[0], t[1]),
        Target::Wall { point, normal } => {
            let n = crate::geom::p2(normal[0], normal[1]);
            let s = crate::motion::wall_side(from, point, normal) / n.norm_2();
            from.sub(n.scale(s))
        }
    }
}

/// The heading towards the target from anywhere: towards the point, or along the wall's normal
/// (towards the wall).
pub fn goal_heading(robot: &Robot) -> Heading {
    match robot.target() {
        Target::Point(t) => Heading::Toward(crate::geom::p2(t[0], t[1])),
        Target::Wall { .. } => {
            let from = robot.position();
            let g = goal_point(robot, from);
            Heading::Dir(g.sub(from))
        }
    }
}

/// Walking round a known outline (vision) from the contact point at `x`: the boundary distance,
/// going each way, to the first corner where the heading towards `goal` is open (no longer into
/// the obstacle). Returns the side with the shorter distance. For a segment, each way leads to one
/// end point.
pub fn shorter_side(ob: &KnownObstacle, x: P2, goal: P2) -> Side {
    let v = &ob.outline;
    let n = v.len();
    // The edge the robot is on (nearest), as index k: from v[k] to v[k+1].
    let mut best = (f64::INFINITY, 0usize);
    let m = if ob.is_segment { 1 } else { n };
    for k in 0..m {
        let d = crate::geom::dist_point_segment(v[k], v[(k + 1) % n], x);
        if d < best.0 {
            best = (d, k);
        }
    }
    let k = best.1;
    if ob.is_segment {
        let a = v[0];
        let b = v[1];
        let da = x.dist(a);
        let db = x.dist(b);
        // Robot on the right of the edge it faces: left-following walks "forward" along it.
        let side_of_x = orient_i(a, b, x);
        let forward_to_b = side_of_x <= 0; // on the right of a→b, Left-following heads to b
        return if (db <= da) == forward_to_b { Side::Left } else { Side::Right };
    }
    let open_at = |j: usize| -> bool {
        let u = v[(j + n - 1) % n];
        let w = v[(j + 1) % n];
        let c = v[j];
        let turn = orient_i(u, c, w);
        let lw = orient_i(c, w, goal);
        let lu = orient_i(c, u, goal);
        let inside = match turn {
            1 => lw > 0 && lu < 0,
            -1 => !(lu >= 0 && lw <= 0),
            _ => lw > 0,
        };
        !inside
    };
    // Counter-clockwise (Left): x → v[k+1] → v[k+2] ...
    let mut dl = x.dist(v[(k + 1) % n]);
    let mut j = (k + 1) % n;
    for _ in 0..n {
        if open_at(j) {
            break;
        }
        dl += v[j].dist(v[(j + 1) % n]);
        j = (j + 1) % n;
    }
    // Clockwise (Right): x → v[k] → v[k-1] ...
    let mut dr = x.dist(v[k]);
    let mut j = k;
    for _ in 0..n {
        if open_at(j) {
            break;
        }
        dr += v[j].dist(v[(j + n - 1) % n]);
        j = (j + n - 1) % n;
    }
    if dl <= dr {
        Side::Left
    } else {
        Side::Right
    }
}

/// Tactile choice of side: the way along the boundary that turns least from the heading to the goal.
pub fn tactile_side(tangent: P2, x: P2, goal: P2) -> Side {
    if tangent.dot(goal.sub(x)) >= 0.0 {
        Side::Left
    } else {
        Side::Right
    }
}
