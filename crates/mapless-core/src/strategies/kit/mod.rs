//! Named building blocks shared by the strategies, one concern per file, each written once.
//!
//! - [`halt`]: why a block or a strategy stopped early ([`Halt`]), and the run's outcome from it.
//! - [`frame`]: the signed axis permutations the §2–§5 strategies run in ([`Frame`]) and the four
//!   local directions ([`Compass`]).
//! - [`framed_robot`]: the robot seen through a frame ([`FramedRobot`]), its contacts
//!   ([`LocalContact`]) and motions ([`MoveEnd`]).
//! - [`goal`]: where the robot heads, and which way round an obstacle (bug-style strategies).
//! - [`polyline`]: known free paths: meeting them, positions on them, walking them.
//! - [`greedy_path`]: the greedy ⟨a, b⟩ path (§3).
//! - [`doubling`]: the doubling walk to a corner (§5).
//! - [`brute_force`]: the brute-force ⟨a⟩ path (§3, §5).
//! - [`follow_region`]: following a rectangle into a box (Oriented-Room-Find Step 1).

pub mod brute_force;
pub mod doubling;
pub mod follow_region;
pub mod frame;
pub mod framed_robot;
pub mod goal;
pub mod greedy_path;
pub mod halt;
pub mod polyline;

pub use brute_force::{brute_force, BruteEnd};
pub use doubling::{doubling_corner, doubling_resume, Corner, Doubling};
pub use follow_region::{follow_to_region, RegionEnd};
pub use frame::{Compass, Frame};
pub use framed_robot::{side_toward, FramedRobot, LocalContact, MoveEnd};
pub use goal::{goal_heading, goal_point, shorter_side, tactile_side};
pub use greedy_path::{greedy, GreedyEnd, GreedyRun, Limits};
pub use halt::{fail, outcome_of, Halt, HaltOr};
pub use polyline::{dist_to_path, first_hit, is_monotone_se, nearest_seg, path_at_x, path_at_y, walk_path, PathPos};
