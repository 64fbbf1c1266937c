//! Fixed-size percepts derived from what a robot knows (for learning agents: the Gymnasium
//! environment's vision observation). Everything here reads the [`Robot`] handle only, so it
//! can use nothing the sensor has not revealed.

use crate::geom::{p2, P2};
use crate::robot::Robot;

/// The distance from the robot along `k` rays, at angles 2πi/k from +x, to the nearest boundary
/// the robot knows: the revealed obstacles (`Robot::known`: vision; none under tactile) and the
/// room's walls (`Robot::bounds`). A ray that meets nothing known within `max_range` reads
/// `max_range`. A reading, not a decision: plain floating point (the robot standing on a
/// boundary reads 0 in the directions into it and along it).
pub fn ray_distances(robot: &Robot, k: usize, max_range: f64) -> Vec<f64> {
    let o = robot.position();
    let mut edges: Vec<(P2, P2)> = vec![];
    for ob in robot.known() {
        let v = &ob.outline;
        if ob.is_segment || v.len() == 2 {
            edges.push((v[0], v[1]));
        } else {
            for i in 0..v.len() {
                edges.push((v[i], v[(i + 1) % v.len()]));
            }
        }
    }
    if let Some(b) = robot.bounds() {
        let c = [b.min, p2(b.max.x, b.min.y), b.max, p2(b.min.x, b.max.y)];
        for i in 0..4 {
            edges.push((c[i], c[(i + 1) % 4]));
        }
    }
    (0..k)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / k as f64;
            let d = p2(a.cos(), a.sin());
            edges.iter().filter_map(|&(p, q)| ray_hit(o, d, p, q)).fold(max_range, f64::min)
        })
        .collect()
}

/// The parameter t ≥ 0 where the ray o + t·d meets the segment pq, if it does.
fn ray_hit(o: P2, d: P2, p: P2, q: P2) -> Option<f64> {
    let e = q.sub(p);
    let w = p.sub(o);
    let den = d.x * e.y - d.y * e.x;
    if den == 0.0 {
        // Parallel: collinear only if o is on the line; then the nearer end point ahead.
        if w.x * d.y - w.y * d.x != 0.0 {
            return None;
        }
        let (tp, tq) = (w.x * d.x + w.y * d.y, (q.x - o.x) * d.x + (q.y - o.y) * d.y);
        return match (tp >= 0.0, tq >= 0.0) {
            (true, true) => Some(tp.min(tq)),
            (false, false) => None,
            _ => Some(0.0),
        };
    }
    let t = (w.x * e.y - w.y * e.x) / den;
    let s = (w.x * d.y - w.y * d.x) / den;
    (t >= 0.0 && (0.0..=1.0).contains(&s)).then_some(t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::Session;
    use crate::scene::Scene;
    use crate::sensor::SensorKind;

    fn room() -> Scene {
        Scene::from_json(
            r#"{"format": "mapless/scene@1", "start": [0, 0], "target": {"kind": "point", "at": [9, 9]},
                "bounds": {"min": [-10, -10], "max": [10, 10]},
                "obstacles": [{"kind": "rect", "min": [2, -1], "max": [3, 1]}]}"#,
        )
        .unwrap()
    }

    #[test]
    fn vision_rays_see_the_revealed_rect_and_the_walls() {
        let mut s = Session::new(&room(), SensorKind::Vision, 0, None, None).unwrap();
        let d = ray_distances(&s.robot(), 4, 100.0);
        assert_eq!(d, vec![2.0, 10.0, 10.0, 10.0]);
    }

    #[test]
    fn tactile_rays_see_only_the_walls() {
        let mut s = Session::new(&room(), SensorKind::Tactile, 0, None, None).unwrap();
        let d = ray_distances(&s.robot(), 4, 100.0);
        assert_eq!(d, vec![10.0, 10.0, 10.0, 10.0]);
        assert_eq!(ray_distances(&s.robot(), 2, 5.0), vec![5.0, 5.0], "capped at max_range");
    }
}
