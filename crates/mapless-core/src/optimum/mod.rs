//! The offline optimum d(S): the length of the shortest obstacle-free path from the start to
//! the target (§1.1 of the paper), exact in 2-D.
//!
//! # Method: lazy A* over the tangent visibility graph
//!
//! A shortest path among polygonal obstacles is a polyline that bends only at obstacle
//! vertices, and only *tautly*: at every bend the obstacle lies inside the turn. So the
//! search vertices are the convex vertices only (for sealed scenes: the points where the
//! union of everything touching them fits in an arc below 180°), and an edge u→w is useful
//! only when it is *tangent* at w (both boundary directions of w's blocked sector lie on one
//! closed side of the line uw) and continues taut at u (the direction leaves u inside the cone
//! between u's sector and the straight continuation). A* runs from the start with the
//! Euclidean (or distance-to-wall) heuristic, which is consistent, so every vertex is closed
//! once with its exact distance.
//!
//! Edges are never built in advance. When a vertex v is expanded, the candidate vertices
//! are read from a bounding-volume tree of all vertices, best-first by box distance from v
//! (a second tree of the occluding, convex obstacles is read in the same order, so after a
//! box at distance d is taken every unread vertex and obstacle is at least d away); each
//! vertex is filtered by the taut cone at v and the tangency at w (two exact orientation
//! tests) before any visibility test, and the visibility of a surviving leg is decided by
//! an R-tree query of the edges whose boxes the leg meets (a slab test, early exit at the
//! first crossing) followed by exact predicates. Occlusion prunes the reading: a convex
//! obstacle hides the open angular interval between its extreme vertices (found by exact
//! orientation) beyond the farthest end of its edges facing v, and, nested inside it, the
//! directions towards the part of its facing chain within radius R of v, beyond R (R grows
//! by a factor 4 from about twice the obstacle's distance; a long edge facing v thus hides
//! its near part early; the distance along a convex chain seen from outside is unimodal, so
//! that part is one interval). The pieces whose radius is below the current box distance
//! are merged into sorted disjoint hidden intervals; a box whose angular extent inside the
//! cone is hidden, or which lies outside the cone, is skipped whole (it holds no visible
//! vertex, or no occluder that adds anything), and a vertex whose direction is hidden is
//! dropped before its leg test. In sealed scenes a hair-width gap between two intervals is
//! closed when the two obstacles touch on the ray between them (the ray cannot pass a
//! touching point). The angles are floating point, intervals shrunk and boxes widened by a
//! margin, so the pruning can only keep too much, never drop a visible vertex: it is a
//! pruning rule, not a decision. (Wall targets: the crossings accepted outside the cone
//! keep the cone out of the pruning.)
//!
//! Why this rather than the peers' full visibility graph (O(N²) edges, O(N² log N) or more
//! to build): the work is proportional to the vertices A* actually expands (those with
//! g + h below d(S)) times the vertices visible from each of them inside its taut cone, which
//! in cluttered scenes is a small constant. Cost per expansion: O(k log N) for the tree walk, k
//! the boxes and vertices met that are not hidden, plus O(log N + m) per leg test, m the
//! edges whose boxes the leg meets. Worst case (an empty plane with obstacles far apart)
//! is O(N) candidates per expansion, i.e. O(N²) leg tests overall, like the peers. On the
//! benchmark's random rectangles (25% coverage, start and target at opposite corners) k is
//! about fifty and does not grow with N, and A* expands E = 499, 3 597 and 47 345
//! vertices for N = 10³, 10⁴, 10⁵ (about a tenth of the 4N corners), so the total is
//! about O(N·k·log N), with no N² term. A triangulation with a funnel (Polyanya) would be
//! faster still on huge maps but needs a constrained triangulation of the free space with
//! exact predicates, which this crate does not have; the R-tree and the predicates are
//! already here.
//!
//! # Rules (the world must agree)
//! - A leg may touch obstacles and run along their edges, never enter an interior, and never
//!   cross a segment obstacle through its relative interior (its endpoints may be passed);
//!   a path that bends at a point inside a segment leaves on the side it came from.
//! - `sealed`: in addition, at every point of a leg that touches obstacles, one whole open
//!   side of the leg must be free of all of them (so no passage through a point where two
//!   obstacles touch, and no run along an edge two obstacles share, the outside of `bounds`
//!   counting as an obstacle); at the leg's ends the direction must border free directions.
//! - Wall targets: the search ends at the perpendicular foot of the last leg when that leg
//!   is valid, or at a point where the wall meets an obstacle edge or the bounds.
//! - Every turn, crossing and incidence decision is [`crate::geom::orient`] or an exact
//!   coordinate comparison.
//!
//! Known limit: one A* state per vertex. Exactness of the taut pruning under ties rests on
//! "a non-taut valid turn can be shortcut"; the one turn rule that is not about tautness
//! (no turning across a segment at a T-junction, squeeze scenes) could in principle lose an
//! exact tie between two parents on opposite sides of that segment.

mod bounds;
mod search;
mod visibility;

use crate::error::{Error, Result};
use crate::geom::{p2, polyline_length, P2};
use crate::scene::{Scene, Target};
use search::{Goal, Mode, Search};
use serde_json::{json, Map, Value};
use visibility::Domain;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OptimumKind {
    Exact,
    Bounds,
    Unreachable,
}

impl OptimumKind {
    pub fn as_str(&self) -> &'static str {
        match self {
            OptimumKind::Exact => "exact",
            OptimumKind::Bounds => "bounds",
            OptimumKind::Unreachable => "unreachable",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Optimum {
    pub kind: OptimumKind,
    /// The exact length (kind Exact), the upper bound (kind Bounds), NaN if unreachable.
    pub length: f64,
    pub lower: f64,
    pub upper: f64,
    /// The path's vertices from the start to the target (Exact), or the path certifying the
    /// upper bound (Bounds); empty if unreachable or no upper path was found.
    pub path: Vec<P2>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct OptimumOptions {
    /// Scenes with more obstacles than this get `Bounds` instead of `Exact`.
    pub exact_limit: usize,
    /// Number of angular cones for the upper-bound search of bounds mode (Clarkson's cone
    /// graph: from each vertex, the nearest visible vertex in each cone).
    pub cones: usize,
}

impl Default for OptimumOptions {
    fn default() -> Self {
        OptimumOptions { exact_limit: 2_000_000, cones: 16 }
    }
}

fn num(x: f64) -> Value {
    if x.is_finite() {
        // + 0.0 turns -0 into 0: d(S) never prints as "-0".
        json!(x + 0.0)
    } else {
        Value::Null
    }
}

impl Optimum {
    /// `{"optimum", "optimum_kind", "optimum_lower", "optimum_upper", "path"}`; non-finite
    /// numbers (unreachable, or no upper bound) are written as null.
    pub fn to_value(&self) -> Value {
        let mut m = Map::new();
        m.insert("optimum".into(), num(self.length));
        m.insert("optimum_kind".into(), json!(self.kind.as_str()));
        m.insert("optimum_lower".into(), num(self.lower));
        m.insert("optimum_upper".into(), num(self.upper));
        m.insert("path".into(), Value::Array(self.path.iter().map(|p| json!([p.x, p.y])).collect()));
        Value::Object(m)
    }
}

/// d(S) with the default options.
pub fn optimum(scene: &Scene) -> Result<Optimum> {
    optimum_with(scene, &OptimumOptions::default())
}

fn goal_of(scene: &Scene) -> Goal {
    match &scene.target {
        Target::Point(t) => Goal::Point(p2(t[0], t[1])),
        Target::Wall { point, normal } => Goal::Wall { p: p2(point[0], point[1]), n: p2(normal[0], normal[1]) },
    }
}

pub fn optimum_with(scene: &Scene, opts: &OptimumOptions) -> Result<Optimum> {
    if scene.dim != 2 {
        return Err(Error::Unsupported(
            "the optimum is implemented for 2-D scenes only; 3-D scenes have no exact or bracketed d(S) yet".into(),
        ));
    }
    let dom = Domain::build(scene);
    let start = scene.start2();
    let search = Search::new(&dom, start, goal_of(scene));
    if scene.obstacles.len() > opts.exact_limit {
        return Ok(bounds::bracket(&search, scene, opts));
    }
    let r = search.run(Mode::Exact, usize::MAX);
    Ok(match r.path {
        Some(path) => {
            let len = polyline_length(&path);
            Optimum { kind: OptimumKind::Exact, length: len, lower: len, upper: len, path }
        }
        None => unreachable(),
    })
}

/// The optimum's exact search on `scene` with its work: the shortest path (None if
/// unreachable) and the vertices expanded. For planners that replan among what they know
/// (`dstar-lite version=any-angle`).
pub fn plan(scene: &Scene) -> (Option<Vec<P2>>, usize) {
    let dom = Domain::build(scene);
    let search = Search::new(&dom, scene.start2(), goal_of(scene));
    let r = search.run(Mode::Exact, usize::MAX);
    (r.path, r.expanded)
}

pub(crate) fn unreachable() -> Optimum {
    Optimum { kind: OptimumKind::Unreachable, length: f64::NAN, lower: f64::NAN, upper: f64::NAN, path: vec![] }
}
