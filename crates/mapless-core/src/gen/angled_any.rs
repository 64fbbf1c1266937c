//! The scene family `angled-any` (Theorem 6.4): rotated rectangles at any angle in the room
//! [0, 2n]², s = (0, 0), t = (n, n).

use super::convex::{params, room, Angles, Kind};
use super::FamilyInfo;
use crate::error::Result;
use crate::params::Params;
use crate::scene::Scene;
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    FamilyInfo {
        name: "angled-any",
        summary: "rotated rectangles at any angle in the room [0,2n]², s at a corner, t = (n, n) (Theorem 6.4)",
        params: params(),
        generate,
    }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    room(n, p, rng, name, Kind::Rects, Angles::Any)
}
