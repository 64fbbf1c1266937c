//! Seeded scene families for the paper's problems (§2 wall, §3 room, §4 point to point) and the
//! hard static cases. Every family returns a validated scene of oriented rectangles, each at
//! least 1×1 (§1.1's unit disc), with non-overlapping interiors, inside the bounds when there are
//! bounds (and not touching the room's walls, §3), none containing the start or a point target.
//!
//! `generate(family, n, seed, params)`; `families()` lists them with their parameters.

use crate::error::{Error, Result};
use crate::geom::{p2, Aabb, P2};
use crate::scene::{Obstacle, Scene, Shape, Target, Touching};
use crate::strategy::ParamSpec;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::{Map, Value};

/// A family: its name, what it is for, and its parameters.
pub struct FamilyInfo {
    pub name: &'static str,
    pub summary: &'static str,
    pub params: Vec<ParamSpec>,
}

const TARGETS: &[&str] = &["wall", "point"];

fn common_params(default_target: &'static str) -> Vec<ParamSpec> {
    vec![ParamSpec::choice("target", TARGETS, default_target, "wall: x = n; point: (n, 0)")]
}

pub fn families() -> Vec<FamilyInfo> {
    let rect_params = |density: f64| {
        vec![
            ParamSpec::float("density", density, Some(0.0), Some(0.9), "fraction of the area the rectangles try to cover"),
            ParamSpec::float("size_min", 1.0, Some(1.0), None, "smallest side"),
            ParamSpec::float("size_max", 0.0, Some(0.0), None, "largest long side (0: max(4, n/4))"),
            ParamSpec::float("aspect_max", 8.0, Some(1.0), None, "largest aspect ratio (log-uniform in [1, aspect_max])"),
            ParamSpec::float("tall", 0.5, Some(0.0), Some(1.0), "probability that a rectangle is taller than wide"),
        ]
    };
    let mut wall = rect_params(0.25);
    wall.push(ParamSpec::float("span", 2.0, Some(0.1), None, "obstacles cover y in [−span·n, span·n]"));
    wall.push(ParamSpec::float(
        "angle",
        0.0,
        Some(-360.0),
        Some(360.0),
        "direction of the wall's normal in degrees (0: the wall x = n; others tilt it, Theorem 2.4)",
    ));
    let room = rect_params(0.3);
    let mut point = rect_params(0.25);
    point.push(ParamSpec::choice("direction", &["random", "ne", "e"], "random", "where t lies from s (at distance n)"));
    let mut bricks = common_params("wall");
    bricks.extend([
        ParamSpec::float("brick_w", 1.0, Some(1.0), None, "brick width (x)"),
        ParamSpec::float("brick_h", 0.0, Some(0.0), None, "brick height (0: √n)"),
        ParamSpec::float("period", 3.0, Some(1.0), None, "distance between columns"),
    ]);
    let mut stairs = common_params("wall");
    stairs.push(ParamSpec::float("step", 0.0, Some(0.0), None, "how much further south each step reaches (0: √n)"));
    let mut lop = common_params("wall");
    lop.push(ParamSpec::float("ratio", 10.0, Some(1.0), None, "long side / short side of each wall"));
    let mut thin = common_params("wall");
    thin.push(ParamSpec::float("count", 0.0, Some(0.0), None, "number of walls (0: n/4)"));
    vec![
        FamilyInfo { name: "rects-wall", summary: "random oriented rectangles between the start and a wall at x = n (§2)", params: wall },
        FamilyInfo { name: "rects-room", summary: "random oriented rectangles in the room [0,2n]², s at a corner, t = (n, n) (§3)", params: {
            let mut r = room;
            r.push(ParamSpec::choice("start", &["corner", "boundary", "inside"], "corner", "where s is"));
            r.push(ParamSpec::float("ratio", 1.0, Some(1.0), None, "rectangular room: [0, 2·ratio·n] × [0, 2n], t = (ratio·n, n) (§3, r = N/n)"));
            r
        } },
        FamilyInfo {
            name: "room-comb",
            summary: "a room crossed by tall vertical bars 1 wide, 2 apart, all reaching past y = n, bottoms near the floor: every iteration of Oriented-Room-Find gains only m + O(1) and costs Θ(n) (§3's worst case)",
            params: vec![
                ParamSpec::float("height", 1.2, Some(0.1), Some(2.0), "bar height as a multiple of n"),
                ParamSpec::float(
                    "spread",
                    0.0,
                    Some(0.0),
                    Some(1.0),
                    "bar bottoms uniform in [0.5, 1.5 + spread·n] (0: all within 1 of the floor, the worst case; 0.8: bottoms spread over the room)",
                ),
            ],
        },
                FamilyInfo { name: "rects-point", summary: "random oriented rectangles around s and a point t at distance n (§4)", params: point },
        FamilyInfo { name: "bricks", summary: "columns of touching bricks (the robot squeezes through the joints), staggered", params: bricks },
        FamilyInfo { name: "staircase", summary: "thin walls each reaching a step further south than the last: Rule 3's worst case", params: stairs },
        FamilyInfo { name: "lopsided", summary: "walls far longer on one side of the robot's line than the other", params: lop },
        FamilyInfo { name: "long-thin", summary: "long walls 1 wide (length n/4..n), random positions, mostly vertical", params: thin },
    ]
}

/// Resolved parameters (declared defaults filled in; unknown names rejected).
/// Names, types and ranges checked once, by the same code as strategy parameters.
fn resolve(fam: &FamilyInfo, given: &Map<String, Value>) -> Result<Map<String, Value>> {
    let given: std::collections::BTreeMap<String, Value> = given.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
    let p = crate::strategy::resolve_params(&format!("family {}", fam.name), &fam.params, &given)?;
    Ok(p.0.into_iter().collect())
}

fn fget(m: &Map<String, Value>, k: &str) -> f64 {
    match m.get(k) {
        Some(Value::Number(x)) => x.as_f64().unwrap_or(0.0),
        Some(Value::String(s)) => s.parse().unwrap_or(0.0),
        _ => 0.0,
    }
}
fn sget<'a>(m: &'a Map<String, Value>, k: &str) -> &'a str {
    m.get(k).and_then(|v| v.as_str()).unwrap_or("")
}

/// Rectangles placed so far, with an overlap test.
struct Placer {
    rects: Vec<Aabb>,
    keep_free: Vec<P2>,
    /// Cell size of the bucket grid.
    cell: f64,
    grid: std::collections::HashMap<(i64, i64), Vec<usize>>,
}

impl Placer {
    fn new(cell: f64, keep_free: Vec<P2>) -> Placer {
        Placer { rects: vec![], keep_free, cell: cell.max(1.0), grid: Default::default() }
    }
    fn cells(&self, b: &Aabb) -> impl Iterator<Item = (i64, i64)> {
        let c = self.cell;
        let (x0, x1) = ((b.min.x / c).floor() as i64, (b.max.x / c).floor() as i64);
        let (y0, y1) = ((b.min.y / c).floor() as i64, (b.max.y / c).floor() as i64);
        (x0..=x1).flat_map(move |i| (y0..=y1).map(move |j| (i, j)))
    }
    /// Interiors disjoint from every placed rectangle (touching allowed) and no kept-free point
    /// within `margin` of the rectangle.
    fn fits(&self, b: &Aabb, margin: f64) -> bool {
        for q in &self.keep_free {
            if q.x >= b.min.x - margin && q.x <= b.max.x + margin && q.y >= b.min.y - margin && q.y <= b.max.y + margin {
                return false;
            }
        }
        let cells: Vec<(i64, i64)> = self.cells(b).collect();
        if cells.len() > 200_000 {
            return self.rects.iter().all(|r| !overlap(r, b));
        }
        for c in cells {
            if let Some(v) = self.grid.get(&c) {
                if v.iter().any(|&i| overlap(&self.rects[i], b)) {
                    return false;
                }
            }
        }
        true
    }
    fn push(&mut self, b: Aabb) {
        let i = self.rects.len();
        let cells: Vec<(i64, i64)> = self.cells(&b).collect();
        for c in cells {
            self.grid.entry(c).or_default().push(i);
        }
        self.rects.push(b);
    }
    fn try_push(&mut self, b: Aabb, margin: f64) -> bool {
        if self.fits(&b, margin) {
            self.push(b);
            true
        } else {
            false
        }
    }
}

fn overlap(a: &Aabb, b: &Aabb) -> bool {
    a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y
}

/// Coordinates are multiples of 1/64 (exact in binary), so that sides of at least 1 stay at
/// least 1 after subtraction and alignments (shared lines, touching) actually occur.
fn q(v: f64) -> f64 {
    (v * 64.0).round() / 64.0
}

/// A rectangle from two corners, snapped to the 1/64 grid, each side at least 1.
fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Aabb {
    let (ax, bx) = (q(x0.min(x1)), q(x0.max(x1)));
    let (ay, by) = (q(y0.min(y1)), q(y0.max(y1)));
    Aabb::new(p2(ax, ay), p2(bx.max(ax + 1.0), by.max(ay + 1.0)))
}

/// A random side pair (w, h) from the size and aspect distributions.
fn random_size(rng: &mut ChaCha8Rng, smin: f64, smax: f64, amax: f64, tall: f64) -> (f64, f64) {
    let long = rng.gen_range(smin..=smax.max(smin));
    let aspect = (rng.gen_range(0.0..=amax.max(1.0).ln())).exp();
    let short = (long / aspect).max(smin).min(long);
    if rng.gen_bool(tall.clamp(0.0, 1.0)) {
        (short, long)
    } else {
        (long, short)
    }
}

fn scatter(rng: &mut ChaCha8Rng, pl: &mut Placer, area: Aabb, m: &Map<String, Value>, n: f64, margin: f64) {
    let density = fget(m, "density");
    let smin = fget(m, "size_min").max(1.0);
    let smax = {
        let v = fget(m, "size_max");
        if v > 0.0 { v } else { (n / 4.0).max(4.0) }
    }
    .max(smin);
    let amax = fget(m, "aspect_max").max(1.0);
    let tall = fget(m, "tall");
    let target_area = density * area.width() * area.height();
    let mut covered = 0.0;
    let mut tries = 0;
    while covered < target_area && tries < 20_000 {
        tries += 1;
        let (w, h) = random_size(rng, smin, smax, amax, tall);
        if w > area.width() || h > area.height() {
            continue;
        }
        let x = rng.gen_range(area.min.x..=area.max.x - w);
        let y = rng.gen_range(area.min.y..=area.max.y - h);
        let b = rect(x, y, x + w, y + h);
        if pl.try_push(b, margin) {
            covered += w * h;
        }
    }
}

fn build(name: String, start: P2, target: Target, bounds: Option<Aabb>, rects: &[Aabb]) -> Result<Scene> {
    let scene = Scene {
        name,
        dim: 2,
        start: vec![start.x, start.y],
        target,
        bounds: bounds.map(|b| (vec![b.min.x, b.min.y], vec![b.max.x, b.max.y])),
        obstacles: rects.iter().map(|b| Obstacle::new(Shape::Rect { min: b.min, max: b.max })).collect(),
        touching: Touching::Squeeze,
        extra: Map::new(),
    };
    scene.validate()?;
    Ok(scene)
}

fn wall_or_point(m: &Map<String, Value>, n: f64) -> (Target, Vec<P2>) {
    if sget(m, "target") == "point" {
        (Target::Point(vec![n, 0.0]), vec![p2(0.0, 0.0), p2(n, 0.0)])
    } else {
        (Target::Wall { point: vec![n, 0.0], normal: vec![1.0, 0.0] }, vec![p2(0.0, 0.0)])
    }
}

/// Generate a scene of `family` with the paper's n (distance from s to t), from `seed`.
pub fn generate(family: &str, n: f64, seed: u64, params: &Map<String, Value>) -> Result<Scene> {
    let all = families();
    let names: Vec<&str> = all.iter().map(|f| f.name).collect();
    let fam = all
        .iter()
        .find(|f| f.name == family)
        .ok_or_else(|| Error::Config(format!("unknown family {family:?} (known: {})", names.join(", "))))?;
    if !(n.is_finite() && n >= 2.0) {
        return Err(Error::Config(format!("family {family}: n must be at least 2, got {n}")));
    }
    let m = resolve(fam, params)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6d61706c657373);
    let name = format!("{family}-n{n}-s{seed}");
    let sq = n.sqrt();
    match family {
        "rects-wall" => {
            let span = fget(&m, "span") * n;
            let angle = fget(&m, "angle");
            let mut pl = Placer::new((n / 8.0).max(2.0), vec![p2(0.0, 0.0)]);
            if angle == 0.0 {
                scatter(&mut rng, &mut pl, rect(0.5, -span, n - 0.5, span), &m, n, 0.25);
                let wall = Target::Wall { point: vec![n, 0.0], normal: vec![1.0, 0.0] };
                return build(name, p2(0.0, 0.0), wall, None, &pl.rects);
            }
            // A tilted wall through n·u, normal u: obstacles in a box around s and the foot,
            // kept on the start's side of the wall.
            let a = angle.to_radians();
            let u = p2(a.cos(), a.sin());
            let foot = u.scale(n);
            let lo = p2(foot.x.min(0.0) - span / 2.0, foot.y.min(0.0) - span / 2.0);
            let hi = p2(foot.x.max(0.0) + span / 2.0, foot.y.max(0.0) + span / 2.0);
            scatter(&mut rng, &mut pl, Aabb::new(lo, hi), &m, n, 0.25);
            let keep: Vec<Aabb> = pl
                .rects
                .iter()
                .copied()
                .filter(|r| r.corners().iter().all(|c| c.x * u.x + c.y * u.y < n - 0.5))
                .collect();
            let wall = Target::Wall { point: vec![foot.x, foot.y], normal: vec![u.x, u.y] };
            build(name, p2(0.0, 0.0), wall, None, &keep)
        }
        "rects-room" => {
            let rr = fget(&m, "ratio").max(1.0);
            let big = q(rr * n);
            let b = Aabb::new(p2(0.0, 0.0), p2(2.0 * big, 2.0 * n));
            let t = p2(big, n);
            let s = match sget(&m, "start") {
                "boundary" => {
                    let (w, h) = (2.0 * big, 2.0 * n);
                    let u = rng.gen_range(0.0..2.0 * (w + h));
                    if u < w {
                        p2(u, 0.0)
                    } else if u < w + h {
                        p2(w, u - w)
                    } else if u < 2.0 * w + h {
                        p2(2.0 * w + h - u, h)
                    } else {
                        p2(0.0, 2.0 * (w + h) - u)
                    }
                }
                "inside" => p2(rng.gen_range(0.0..2.0 * big), rng.gen_range(0.0..2.0 * n)),
                _ => p2(0.0, 0.0),
            };
            let mut pl = Placer::new((n / 8.0).max(2.0), vec![s, t]);
            // Obstacles do not touch the walls (§3).
            scatter(&mut rng, &mut pl, rect(0.5, 0.5, 2.0 * big - 0.5, 2.0 * n - 0.5), &m, n, 0.25);
            build(name, s, Target::Point(vec![t.x, t.y]), Some(b), &pl.rects)
        }
        "room-comb" => {
            let b = Aabb::new(p2(0.0, 0.0), p2(2.0 * n, 2.0 * n));
            let (s, t) = (p2(0.0, 0.0), p2(n, n));
            let hgt = fget(&m, "height") * n;
            let mut pl = Placer::new((n / 8.0).max(2.0), vec![s, t]);
            let mut x = 1.0;
            while x + 1.0 <= 2.0 * n - 0.5 {
                // Bottoms near the floor (spread 0): Step 3's greedy ⟨+x,−y⟩ path runs down
                // the bar at x̂ and under all the others, so y0 stays ≈ 1, each Step 2 climbs
                // ≈ n and gains only the next bar past t̃, and Step 1 pays ≈ 2m per bar.
                let lo = rng.gen_range(0.5..1.5 + fget(&m, "spread") * n);
                let hi = (lo + hgt).min(2.0 * n - 0.5);
                if hi - lo >= 1.0 {
                    pl.try_push(rect(x, lo, x + 1.0, hi), 0.25);
                }
                x += 2.0;
            }
            build(name, s, Target::Point(vec![t.x, t.y]), Some(b), &pl.rects)
        }
                "rects-point" => {
            let phi = match sget(&m, "direction") {
                "ne" => std::f64::consts::FRAC_PI_4,
                "e" => 0.0,
                _ => rng.gen_range(0.0..std::f64::consts::TAU),
            };
            let t = p2(n * phi.cos(), n * phi.sin());
            let s = p2(0.0, 0.0);
            let lo = p2(s.x.min(t.x) - n / 2.0, s.y.min(t.y) - n / 2.0);
            let hi = p2(s.x.max(t.x) + n / 2.0, s.y.max(t.y) + n / 2.0);
            let mut pl = Placer::new((n / 8.0).max(2.0), vec![s, t]);
            scatter(&mut rng, &mut pl, Aabb::new(lo, hi), &m, n, 0.25);
            build(name, s, Target::Point(vec![t.x, t.y]), None, &pl.rects)
        }
        "bricks" => {
            let (target, free) = wall_or_point(&m, n);
            let bw = fget(&m, "brick_w").max(1.0);
            let bh = {
                let v = fget(&m, "brick_h");
                if v > 0.0 { v } else { sq.max(1.0) }
            };
            let period = fget(&m, "period").max(bw);
            let height = 2.0 * n;
            let mut pl = Placer::new((n / 8.0).max(2.0), free);
            let mut x = 1.0 + rng.gen_range(0.0..period.min(2.0));
            let mut col = 0;
            while x + bw <= n - 0.5 {
                let off = if col % 2 == 0 { 0.0 } else { bh / 2.0 } + rng.gen_range(0.0..bh / 4.0);
                let mut y = -height - off;
                while y < height {
                    let b = rect(x, y, x + bw, y + bh);
                    pl.try_push(b, 0.0);
                    y += bh;
                }
                x += period;
                col += 1;
            }
            build(name, p2(0.0, 0.0), target, None, &pl.rects)
        }
        "staircase" => {
            let (target, free) = wall_or_point(&m, n);
            let step = {
                let v = fget(&m, "step");
                if v > 0.0 { v } else { sq.max(1.0) }
            };
            let mut pl = Placer::new((n / 8.0).max(2.0), free);
            let mut x = 1.0;
            let mut i = 0.0;
            let top = rng.gen_range(2.0..(2.0 + step));
            while x + 1.0 <= n - 0.5 {
                let south = -(i + 1.0) * step - rng.gen_range(0.0..step / 2.0);
                let b = rect(x, south, x + 1.0, top + i * 0.5);
                pl.try_push(b, 0.25);
                x += 2.0 + rng.gen_range(0.0..1.0);
                i += 1.0;
            }
            build(name, p2(0.0, 0.0), target, None, &pl.rects)
        }
        "lopsided" => {
            let (target, free) = wall_or_point(&m, n);
            let ratio = fget(&m, "ratio").max(1.0);
            let mut pl = Placer::new((n / 8.0).max(2.0), free);
            let mut x = 1.0 + rng.gen_range(0.0..2.0);
            while x + 1.0 <= n - 0.5 {
                let short = rng.gen_range(1.0..(sq + 1.0));
                let long = short * ratio + rng.gen_range(0.0..n);
                let north_long = rng.gen_bool(0.5);
                let (lo, hi) = if north_long { (-short, long) } else { (-long, short) };
                let w = rng.gen_range(1.0..2.0);
                pl.try_push(rect(x, lo, x + w, hi), 0.25);
                x += w + rng.gen_range(1.0..(sq + 1.0));
            }
            build(name, p2(0.0, 0.0), target, None, &pl.rects)
        }
        "long-thin" => {
            let (target, free) = wall_or_point(&m, n);
            let count = {
                let v = fget(&m, "count");
                if v > 0.0 { v as usize } else { (n / 4.0).ceil() as usize }
            };
            let mut pl = Placer::new((n / 8.0).max(2.0), free);
            let mut placed = 0;
            let mut tries = 0;
            while placed < count && tries < 50 * count + 100 {
                tries += 1;
                let len = rng.gen_range(n / 4.0..=n).max(1.0);
                let vertical = rng.gen_bool(0.8);
                let (w, h) = if vertical { (1.0, len) } else { (len, 1.0) };
                let x = rng.gen_range(0.5..(n - 0.5 - w).max(0.6));
                let y = rng.gen_range(-n..n) - h / 2.0;
                if pl.try_push(rect(x, y, x + w, y + h), 0.25) {
                    placed += 1;
                }
            }
            build(name, p2(0.0, 0.0), target, None, &pl.rects)
        }
        _ => Err(Error::Config(format!("family {family}: no generator"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn every_family_generates_valid_seeded_scenes() {
        for f in families() {
            for seed in 0..5 {
                let a = generate(f.name, 40.0, seed, &Map::new()).unwrap();
                let b = generate(f.name, 40.0, seed, &Map::new()).unwrap();
                assert_eq!(a, b, "{} is not reproducible", f.name);
                assert!(a.assumptions_met());
                assert!(!a.obstacles.is_empty(), "{} seed {seed} is empty", f.name);
            }
        }
    }
}
