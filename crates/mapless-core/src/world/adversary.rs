//! The hook through which an online adversary builds the scene while the robot moves. It lives
//! beside the world, not in `adversary/` (the adversaries themselves and their registry) or in
//! `motion` (the robot's vocabulary): the world calls it before every straight motion and it
//! writes the world's truth (the [`SolidSet`]), so it depends on the free space and the scene,
//! never on the robot's motions.

use crate::geom::P2;
use crate::scene::Obstacle;
use crate::space::SolidSet;

/// Something that builds the scene while the robot moves (the lower-bound adversaries). It is
/// asked before every straight piece of motion (each `move_to`, and each piece of boundary
/// following before it is walked) and may commit obstacles that the robot has not sensed yet
/// (pushing them to the set and to `committed`, or, where the new solid and an existing one form
/// one solid under the scene's touching rule, replacing that obstacle in `committed` by the
/// union); it must never contradict what the robot already knows.
pub trait Adversary {
    fn before_motion(&mut self, from: P2, to: P2, set: &mut SolidSet, committed: &mut Vec<Obstacle>);
    /// Whether a straight motion is shown as far as the robot would walk it in the scene as it
    /// stands (to its first block), instead of to the point it was sent to (the default).
    fn sees_walked_part(&self) -> bool {
        false
    }
}
