//! Small integer-lattice scenes where ties are the common case (issue 9): 1–4 axis-parallel
//! rectangles with integer corners, touching allowed; start and target at lattice points,
//! including on obstacle edges and corners and on window lines; wall targets at integer
//! distance; rooms with the start at each corner. Each generator forces one named tie with
//! high probability, then puts the whole scene through one of the eight signed axis
//! permutations (exact in binary), so every orientation of every tie is met.
use super::Rng;
use mapless_core::{Scene, Shape, Target};
use serde_json::{json, Value};

/// An integer rectangle [x0, x1] × [y0, y1].
pub type R = [i64; 4];

fn overlap(a: &R, b: &R) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}
fn strictly_inside(r: &R, p: (i64, i64)) -> bool {
    r[0] < p.0 && p.0 < r[2] && r[1] < p.1 && p.1 < r[3]
}

/// Apply one of the eight signed permutations (k in 0..8) to a point.
pub fn frame(k: u64, p: (i64, i64)) -> (i64, i64) {
    let (x, y) = if k & 4 != 0 { (p.1, p.0) } else { p };
    (if k & 1 != 0 { -x } else { x }, if k & 2 != 0 { -y } else { y })
}
fn frame_rect(k: u64, r: &R) -> R {
    let a = frame(k, (r[0], r[1]));
    let b = frame(k, (r[2], r[3]));
    [a.0.min(b.0), a.1.min(b.1), a.0.max(b.0), a.1.max(b.1)]
}

/// A rectangle of width w and height h with its south-west corner at (x, y); the tie, if any,
/// moves one of its horizontal edges onto the given y.
fn rect(x: i64, y: i64, w: i64, h: i64) -> R {
    [x, y, x + w.max(1), y + h.max(1)]
}

fn add(rects: &mut Vec<R>, r: R, free: &[(i64, i64)]) {
    if rects.iter().any(|o| overlap(o, &r)) || free.iter().any(|&p| strictly_inside(&r, p)) {
        return;
    }
    rects.push(r);
}

fn obstacles(rects: &[R], k: u64) -> Value {
    Value::Array(
        rects
            .iter()
            .map(|r| {
                let r = frame_rect(k, r);
                json!({"kind": "rect", "min": [r[0], r[1]], "max": [r[2], r[3]]})
            })
            .collect(),
    )
}

/// The ties forced in the wall scenes (§2's rules), one per scene, cycling with the seed.
pub const WALL_TIES: [&str; 7] =
    ["none", "corner on window edge", "edge on the robot's y", "corner at distance tau", "start on an edge", "start at a corner", "touching column"];

/// A wall scene: start (0, 0), the wall x = n (n integer, 2..16), before the frame `seed % 8`.
pub fn wall_scene(seed: u64) -> (Scene, &'static str) {
    let mut g = Rng(seed.wrapping_mul(0x2545F4914F6CDD1D) ^ 0x5151);
    let tie = WALL_TIES[(seed / 8 % WALL_TIES.len() as u64) as usize];
    // n a perfect square for the τ tie (τ = W/√n = √n), even for the window tie (±n/2 integer).
    let n = match tie {
        "corner at distance tau" => [4, 9, 16][g.int(0, 2) as usize],
        "corner on window edge" => 2 * g.int(1, 8),
        _ => g.int(2, 16),
    };
    let count = g.int(1, 4);
    let mut rects: Vec<R> = vec![];
    let free = [(0, 0)];
    for i in 0..count * 3 {
        if rects.len() as i64 >= count {
            break;
        }
        let x = g.int(0, n - 1);
        let w = g.int(1, 3);
        let h = if g.int(0, 3) == 0 { g.int(n, 4 * n) } else { g.int(1, n) };
        let mut y = g.int(-n, n) - h / 2;
        let first = i == 0;
        match tie {
            "corner on window edge" if first || g.int(0, 1) == 0 => {
                let e = if g.int(0, 1) == 0 { n / 2 } else { -n / 2 };
                y = if g.int(0, 1) == 0 { e } else { e - h };
            }
            "edge on the robot's y" if first || g.int(0, 1) == 0 => y = if g.int(0, 1) == 0 { 0 } else { -h },
            "corner at distance tau" if first || g.int(0, 1) == 0 => {
                let t = (n as f64).sqrt() as i64;
                y = if g.int(0, 1) == 0 { t - h } else { -t };
            }
            _ => {}
        }
        let mut x = x;
        if first && (tie == "start on an edge" || tie == "start at a corner") {
            x = if g.int(0, 1) == 0 { 0 } else { -w };
            if tie == "start at a corner" {
                y = if g.int(0, 1) == 0 { 0 } else { -h };
            } else {
                y = -g.int(1, h.max(2) - 1).min(h - 1).max(0);
                if y == 0 || y == -h {
                    y = -(h / 2).max(1);
                }
            }
        }
        if tie == "touching column" && !rects.is_empty() {
            // Stack on the previous one (shared edge), or put it beside it (shared edge).
            let p = rects[rects.len() - 1];
            let r = if g.int(0, 1) == 0 { rect(p[0] + g.int(-1, 1), p[3], w, h) } else { rect(p[2], p[1] + g.int(-1, 1), w, h) };
            add(&mut rects, r, &free);
            continue;
        }
        add(&mut rects, rect(x, y, w, h), &free);
    }
    let k = seed % 8;
    let pt = frame(k, (n, 0));
    let nr = frame(k, (1, 0));
    let v = json!({"format": "mapless/scene@1", "name": format!("lattice-wall-{seed}"), "dim": 2, "start": [0, 0],
        "target": {"kind": "wall", "point": [pt.0, pt.1], "normal": [nr.0, nr.1]}, "obstacles": obstacles(&rects, k)});
    (Scene::from_value(&v).expect("lattice wall scene"), tie)
}

/// The ties forced in the room scenes (§3).
pub const ROOM_TIES: [&str; 5] = ["none", "target on an edge", "target at a corner", "touching column", "edge on a path line"];

/// A room scene: the room [0, 2a] × [0, 2b] (a, b integers in 2..8), the target at its centre,
/// the start at corner `seed % 4`.
pub fn room_scene(seed: u64) -> (Scene, &'static str) {
    let mut g = Rng(seed.wrapping_mul(0x9E3779B97F4A7C15) ^ 0x7007);
    let tie = ROOM_TIES[(seed / 4 % ROOM_TIES.len() as u64) as usize];
    let (a, b) = (g.int(2, 8), g.int(2, 8));
    let (w, h) = (2 * a, 2 * b);
    let corner = [(0, 0), (w, 0), (w, h), (0, h)][(seed % 4) as usize];
    let t = (a, b);
    let free = [corner, t];
    let count = g.int(1, 4);
    let mut rects: Vec<R> = vec![];
    for i in 0..count * 3 {
        if rects.len() as i64 >= count {
            break;
        }
        let rw = g.int(1, a.max(2));
        let rh = g.int(1, b.max(2));
        let mut x = g.int(0, w - rw);
        let mut y = g.int(0, h - rh);
        let first = i == 0;
        match tie {
            "target on an edge" if first => {
                if g.int(0, 1) == 0 {
                    x = if g.int(0, 1) == 0 { a } else { a - rw };
                    y = (b - g.int(0, rh)).clamp(0, h - rh);
                } else {
                    y = if g.int(0, 1) == 0 { b } else { b - rh };
                    x = (a - g.int(0, rw)).clamp(0, w - rw);
                }
            }
            "target at a corner" if first => {
                x = if g.int(0, 1) == 0 { a } else { a - rw };
                y = if g.int(0, 1) == 0 { b } else { b - rh };
            }
            "edge on a path line" => {
                if g.int(0, 1) == 0 {
                    y = if g.int(0, 1) == 0 { b } else { b - rh };
                } else {
                    x = if g.int(0, 1) == 0 { a } else { a - rw };
                }
            }
            "touching column" if !rects.is_empty() => {
                let p = rects[rects.len() - 1];
                if g.int(0, 1) == 0 {
                    x = p[0];
                    y = p[3];
                } else {
                    x = p[2];
                    y = p[1];
                }
            }
            _ => {}
        }
        let r = rect(x, y, rw, rh);
        if r[0] < 0 || r[1] < 0 || r[2] > w || r[3] > h {
            continue;
        }
        add(&mut rects, r, &free);
    }
    let v = json!({"format": "mapless/scene@1", "name": format!("lattice-room-{seed}"), "dim": 2, "start": [corner.0, corner.1],
        "target": {"kind": "point", "at": [t.0, t.1]}, "bounds": {"min": [0, 0], "max": [w, h]}, "obstacles": obstacles(&rects, 0)});
    (Scene::from_value(&v).expect("lattice room scene"), tie)
}

/// The ties forced in the point scenes (§4).
pub const POINT_TIES: [&str; 6] =
    ["none", "target on an edge", "target at a corner", "edge on the start's line", "start on an edge", "touching column"];

/// A point scene: start (0, 0), target at a lattice point north-east of it (2 ≤ n ≤ 14), then
/// the frame `seed % 8`.
pub fn point_scene(seed: u64) -> (Scene, &'static str) {
    let mut g = Rng(seed.wrapping_mul(0xD1B54A32D192ED03) ^ 0x9009);
    let tie = POINT_TIES[(seed / 8 % POINT_TIES.len() as u64) as usize];
    let (tx, ty) = loop {
        let t = (g.int(0, 10), g.int(0, 10));
        if t.0 * t.0 + t.1 * t.1 >= 4 {
            break t;
        }
    };
    let free = [(0, 0), (tx, ty)];
    let count = g.int(1, 4);
    let mut rects: Vec<R> = vec![];
    for i in 0..count * 3 {
        if rects.len() as i64 >= count {
            break;
        }
        let rw = g.int(1, 4);
        let rh = g.int(1, 4);
        let mut x = g.int(-2, tx + 1);
        let mut y = g.int(-2, ty + 1);
        let first = i == 0;
        match tie {
            "target on an edge" if first => {
                x = if g.int(0, 1) == 0 { tx } else { tx - rw };
                y = ty - g.int(0, rh);
            }
            "target at a corner" if first => {
                x = if g.int(0, 1) == 0 { tx } else { tx - rw };
                y = if g.int(0, 1) == 0 { ty } else { ty - rh };
            }
            "edge on the start's line" => {
                if g.int(0, 1) == 0 {
                    y = if g.int(0, 1) == 0 { 0 } else { -rh };
                } else {
                    x = if g.int(0, 1) == 0 { 0 } else { -rw };
                }
            }
            "start on an edge" if first => {
                x = if g.int(0, 1) == 0 { 0 } else { -rw };
                y = -g.int(0, rh);
            }
            "touching column" if !rects.is_empty() => {
                let p = rects[rects.len() - 1];
                if g.int(0, 1) == 0 {
                    x = p[0] + g.int(-1, 1);
                    y = p[3];
                } else {
                    x = p[2];
                    y = p[1] + g.int(-1, 1);
                }
            }
            _ => {}
        }
        add(&mut rects, rect(x, y, rw, rh), &free);
    }
    let k = seed % 8;
    let t = frame(k, (tx, ty));
    let v = json!({"format": "mapless/scene@1", "name": format!("lattice-point-{seed}"), "dim": 2, "start": [0, 0],
        "target": {"kind": "point", "at": [t.0, t.1]}, "obstacles": obstacles(&rects, k)});
    (Scene::from_value(&v).expect("lattice point scene"), tie)
}

/// The scene scaled by k about the origin (the fuzzer's half-lattice scenes: k = 1.5).
pub fn scaled(s: &Scene, k: f64) -> Scene {
    let mut t = s.clone();
    for v in [&mut t.start] {
        v.iter_mut().for_each(|x| *x *= k);
    }
    match &mut t.target {
        Target::Point(p) => p.iter_mut().for_each(|x| *x *= k),
        Target::Wall { point, .. } => point.iter_mut().for_each(|x| *x *= k),
    }
    if let Some((a, b)) = &mut t.bounds {
        a.iter_mut().chain(b.iter_mut()).for_each(|x| *x *= k);
    }
    for o in &mut t.obstacles {
        if let Shape::Rect { min, max } = &mut o.shape {
            *min = min.scale(k);
            *max = max.scale(k);
        }
    }
    t
}
