//! The scene family `angled-room` (§6.1): rotated rectangles angled in [0, π/2] in the room
//! [0, 2n]², s = (0, 0), t = (n, n); the scenes of the angled room algorithm before Theorem 6.3.

use super::convex::{params, room, Angles, Kind};
use super::FamilyInfo;
use crate::error::Result;
use crate::params::Params;
use crate::scene::Scene;
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    FamilyInfo {
        name: "angled-room",
        summary: "rotated rectangles angled in [0, π/2] (longest edge) in the room [0,2n]², s at a corner, t = (n, n) (§6.1)",
        params: params(),
        generate,
    }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    room(n, p, rng, name, Kind::Rects, Angles::Quarter)
}
