//! The scene family `angled-excluded` (Theorem 6.3): rotated rectangles at any angle outside
//! a known excluded range (d1, d2), in the room [0, 2n]², s = (0, 0), t = (n, n).

use super::convex::{params, room, Angles, Kind};
use super::FamilyInfo;
use crate::error::{Error, Result};
use crate::params::{ParamSpec, Params};
use crate::scene::Scene;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

pub fn info() -> FamilyInfo {
    let mut ps = params();
    ps.push(ParamSpec::float("d1", PI / 5.0, Some(0.0), Some(PI), "start of the excluded range (radians)"));
    ps.push(ParamSpec::float("d2", PI / 4.0, Some(0.0), Some(PI), "end of the excluded range (radians, > d1)"));
    FamilyInfo {
        name: "angled-excluded",
        summary: "rotated rectangles at any angle outside the excluded range (d1, d2), in the room [0,2n]² (Theorem 6.3)",
        params: ps,
        generate,
    }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let (d1, d2) = (p.f64("d1"), p.f64("d2"));
    if !(d2 > d1) {
        return Err(Error::Config(format!("parameter d2 = {d2} must be greater than d1 = {d1}")));
    }
    room(n, p, rng, name, Kind::Rects, Angles::Excluding(d1, d2))
}
