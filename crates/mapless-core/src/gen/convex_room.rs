//! The scene family `convex-room` (§6.2): convex polygons, each holding a disc of unit
//! diameter, in the room [0, 2n]², s = (0, 0), t = (n, n); `angles` says whether their longest
//! diagonals are angled in [0, π/2] (the angled room algorithm) or anywhere (the randomized one).

use super::convex::{params, room, Angles, Kind};
use super::FamilyInfo;
use crate::error::Result;
use crate::params::{ParamSpec, Params};
use crate::scene::Scene;
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    let mut ps = params();
    ps.push(ParamSpec::choice("angles", &["quarter", "any"], "quarter", "longest diagonals angled in [0, π/2] or anywhere"));
    FamilyInfo {
        name: "convex-room",
        summary: "convex polygons (3–8 vertices, unit disc inside) in the room [0,2n]², s at a corner, t = (n, n) (§6.2)",
        params: ps,
        generate,
    }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let angles = if p.str("angles") == "any" { Angles::Any } else { Angles::Quarter };
    room(n, p, rng, name, Kind::Polygons, angles)
}
