//! The 3-D problem: boxes, bounds, touching rule, start and goal; the exact leg test and the
//! goal's potential (the distance to the target point, or to the target plane).

use super::exact::{dist, BoxSet, Box3, P3};
use super::prism::PrismSet;

#[derive(Clone, Debug)]
pub(crate) enum Goal3 {
    Point(P3),
    /// The plane {x : (x − p)·n = 0}; `axis` is Some(k) when n is a multiple of the k-th unit
    /// vector (then the plane is x_k = p_k and every foot on it is exact).
    Plane { p: P3, n: P3, norm: f64, axis: Option<usize> },
}

pub(crate) struct Problem {
    pub boxes: BoxSet,
    /// The lower bound's obstacles: the boxes, and in sealed scenes a bridge box across every
    /// face contact of two boxes (the span of the contact in its two axes, the union's extent in
    /// the third: inside the two boxes or on their contact, none of which a sealed path crosses).
    pub lower_boxes: BoxSet,
    /// Sealed scenes: the closed sets where two obstacles (or an obstacle and the bounds' walls)
    /// touch. An upper path never touches them (stricter than the sealed rule, so every path
    /// accepted is valid under it).
    pub contacts: Option<BoxSet>,
    /// The prisms (squeeze only: sealed scenes with prisms are refused).
    pub prisms: PrismSet,
    pub bounds: Option<Box3>,
    pub start: P3,
    pub goal: Goal3,
}

impl Problem {
    /// The goal's potential: |x t|, or the distance from x to the plane. 1-Lipschitz.
    pub fn h(&self, x: &P3) -> f64 {
        match &self.goal {
            Goal3::Point(t) => dist(x, t),
            Goal3::Plane { p, n, norm, axis } => match axis {
                Some(k) => (x[*k] - p[*k]).abs(),
                None => ((x[0] - p[0]) * n[0] + (x[1] - p[1]) * n[1] + (x[2] - p[2]) * n[2]).abs() / norm,
            },
        }
    }

    /// Is x on the target (the point itself, or on the plane: exact for an axis plane)?
    pub fn on_goal(&self, x: &P3) -> bool {
        match &self.goal {
            Goal3::Point(t) => x == t,
            Goal3::Plane { p, axis: Some(k), .. } => x[*k] == p[*k],
            Goal3::Plane { .. } => self.h(x) == 0.0,
        }
    }

    /// The foot of the perpendicular from x on the plane (exact for an axis plane, rounded
    /// otherwise). For a point target, the target.
    pub fn foot(&self, x: &P3) -> P3 {
        match &self.goal {
            Goal3::Point(t) => *t,
            Goal3::Plane { p, axis: Some(k), .. } => {
                let mut f = *x;
                f[*k] = p[*k];
                f
            }
            Goal3::Plane { p, n, norm, .. } => {
                let s = ((x[0] - p[0]) * n[0] + (x[1] - p[1]) * n[1] + (x[2] - p[2]) * n[2]) / (norm * norm);
                [x[0] - s * n[0], x[1] - s * n[1], x[2] - s * n[2]]
            }
        }
    }

    pub fn in_bounds(&self, x: &P3) -> bool {
        self.bounds.map_or(true, |b| b.contains_closed(x))
    }

    /// A leg of a real path: in the bounds (a box is convex: both ends inside), meeting no
    /// obstacle's interior, and in sealed scenes touching no contact set. Exact.
    pub fn leg_ok(&self, a: &P3, b: &P3) -> bool {
        if !(self.in_bounds(a) && self.in_bounds(b)) {
            return false;
        }
        if self.boxes.blocked(a, b, 0.0, true) || self.prisms.blocked(a, b) {
            return false;
        }
        match &self.contacts {
            Some(c) => !c.blocked(a, b, 0.0, false),
            None => true,
        }
    }

    /// The lower bound's visibility rule: is some point (1−λ)a + λb strictly inside an obstacle
    /// shrunk by (1−λ)ra + λrb? Never "blocked" wrongly (`BoxSet::blocked_tapered`,
    /// `Prism3::blocked_tapered`).
    pub fn lower_blocked(&self, a: &P3, b: &P3, ra: f64, rb: f64) -> bool {
        self.lower_boxes.blocked_tapered(a, b, ra, rb) || self.prisms.blocked_tapered(a, b, ra, rb)
    }

    /// The last leg from x: to the target point, or perpendicular to the plane, if it is a
    /// valid leg: (its end, its length).
    pub fn goal_leg(&self, x: &P3) -> Option<(P3, f64)> {
        if self.on_goal(x) {
            return Some((*x, 0.0));
        }
        let f = self.foot(x);
        if self.leg_ok(x, &f) {
            Some((f, self.h(x)))
        } else {
            None
        }
    }
}
