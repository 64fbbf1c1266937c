//! The axis-parallel frames of §2–§5. Every strategy of §2–§5 is stated for one orientation (the
//! wall to the east; the target to the north-east of the start). A [`Frame`] is a signed
//! permutation of the axes (mirror in x, mirror in y, swap x and y): it is exact in floating point
//! (it only negates and swaps coordinates, no translation), so a strategy written in its local
//! frame lands on exactly the world coordinates it means. [`Compass`] names the four axis
//! directions of a local frame.

use crate::geom::{p2, Aabb, P2};
use crate::motion::{Heading, Side, Until};

/// A signed permutation of the axes: world = M · local, M orthogonal with entries 0, ±1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    m: [[f64; 2]; 2],
}

impl Frame {
    pub const IDENTITY: Frame = Frame { m: [[1.0, 0.0], [0.0, 1.0]] };
    /// `swap` first exchanges the local axes, then `flip_x`/`flip_y` negate world x / y.
    pub fn new(flip_x: bool, flip_y: bool, swap: bool) -> Frame {
        let sx = if flip_x { -1.0 } else { 1.0 };
        let sy = if flip_y { -1.0 } else { 1.0 };
        if swap {
            Frame { m: [[0.0, sx], [sy, 0.0]] }
        } else {
            Frame { m: [[sx, 0.0], [0.0, sy]] }
        }
    }
    /// All eight frames, identity first.
    pub fn all() -> Vec<Frame> {
        let mut v = vec![];
        for swap in [false, true] {
            for fy in [false, true] {
                for fx in [false, true] {
                    v.push(Frame::new(fx, fy, swap));
                }
            }
        }
        v
    }
    fn mul(a: [[f64; 2]; 2], b: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
        let mut r = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
            }
        }
        r
    }
    /// The frame whose local coordinates are `inner`'s local coordinates read in `self`:
    /// world = self · inner · local.
    pub fn then(self, inner: Frame) -> Frame {
        Frame { m: Frame::mul(self.m, inner.m) }
    }
    /// Mirror the local y axis (y → −y) on top of this frame.
    pub fn mirror_y(self) -> Frame {
        self.then(Frame::new(false, true, false))
    }
    /// Exchange the local axes on top of this frame.
    pub fn swapped(self) -> Frame {
        self.then(Frame::new(false, false, true))
    }
    fn ap(m: &[[f64; 2]; 2], v: P2) -> P2 {
        // Entries are 0 or ±1: each coordinate is exactly ±v.x or ±v.y.
        let pick = |a: f64, b: f64| if a != 0.0 { a * v.x } else { b * v.y };
        p2(pick(m[0][0], m[0][1]), pick(m[1][0], m[1][1]))
    }
    pub fn to_world(&self, l: P2) -> P2 {
        Frame::ap(&self.m, l)
    }
    pub fn to_local(&self, w: P2) -> P2 {
        let t = [[self.m[0][0], self.m[1][0]], [self.m[0][1], self.m[1][1]]];
        Frame::ap(&t, w)
    }
    /// Does the frame reverse orientation (so that "obstacle on the left" swaps sides)?
    pub fn reflects(&self) -> bool {
        self.m[0][0] * self.m[1][1] - self.m[0][1] * self.m[1][0] < 0.0
    }
    pub(super) fn side(&self, s: Side) -> Side {
        if self.reflects() {
            s.flip()
        } else {
            s
        }
    }
    pub(super) fn until(&self, u: Until) -> Until {
        match u {
            Until::X(v) => {
                // Local x axis maps to world column 0.
                if self.m[0][0] != 0.0 {
                    Until::X(self.m[0][0] * v)
                } else {
                    Until::Y(self.m[1][0] * v)
                }
            }
            Until::Y(v) => {
                if self.m[1][1] != 0.0 {
                    Until::Y(self.m[1][1] * v)
                } else {
                    Until::X(self.m[0][1] * v)
                }
            }
            Until::Line(a, b) => Until::Line(self.to_world(a), self.to_world(b)),
            Until::Point(p) => Until::Point(self.to_world(p)),
            Until::Opens(Heading::Toward(p)) => Until::Opens(Heading::Toward(self.to_world(p))),
            Until::Opens(Heading::Dir(v)) => Until::Opens(Heading::Dir(self.to_world(v))),
            other => other,
        }
    }
}

/// The four axis directions of the paper ("north"/"south"/"east"/"west", §1.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Compass {
    E,
    N,
    W,
    S,
}

impl Compass {
    pub fn v(self) -> P2 {
        match self {
            Compass::E => p2(1.0, 0.0),
            Compass::N => p2(0.0, 1.0),
            Compass::W => p2(-1.0, 0.0),
            Compass::S => p2(0.0, -1.0),
        }
    }
    pub fn opp(self) -> Compass {
        match self {
            Compass::E => Compass::W,
            Compass::N => Compass::S,
            Compass::W => Compass::E,
            Compass::S => Compass::N,
        }
    }
    pub fn horizontal(self) -> bool {
        matches!(self, Compass::E | Compass::W)
    }
    /// The two directions perpendicular to this one.
    pub fn perp(self) -> [Compass; 2] {
        if self.horizontal() {
            [Compass::N, Compass::S]
        } else {
            [Compass::E, Compass::W]
        }
    }
    /// The coordinate of p along this direction (exact: ±p.x or ±p.y).
    pub fn coord(self, p: P2) -> f64 {
        match self {
            Compass::E => p.x,
            Compass::N => p.y,
            Compass::W => -p.x,
            Compass::S => -p.y,
        }
    }
    /// p with its coordinate along this direction set to c (the other coordinate unchanged).
    pub fn with_coord(self, p: P2, c: f64) -> P2 {
        match self {
            Compass::E => p2(c, p.y),
            Compass::N => p2(p.x, c),
            Compass::W => p2(-c, p.y),
            Compass::S => p2(p.x, -c),
        }
    }
    /// The follow condition "the coordinate along this direction reaches c".
    pub fn until(self, c: f64) -> Until {
        match self {
            Compass::E => Until::X(c),
            Compass::N => Until::Y(c),
            Compass::W => Until::X(-c),
            Compass::S => Until::Y(-c),
        }
    }
    /// The farthest coordinate of a box along this direction.
    pub fn far(self, b: &Aabb) -> f64 {
        match self {
            Compass::E => b.max.x,
            Compass::N => b.max.y,
            Compass::W => -b.min.x,
            Compass::S => -b.min.y,
        }
    }
}
