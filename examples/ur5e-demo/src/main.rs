//! A downstream crate using kinc-generated kinematics: forward kinematics and the Jacobian of a
//! UR5e, compiled from `robots/ur5e.yaml` by `build.rs`.

kinc_runtime::include_kinematics!("ur5e");

use kinc_runtime::Kinematics;

/// Prints the tip pose and the Jacobian's determinant at a configuration.
fn main() {
    let q = [0.1, -1.2, 1.4, -0.3, 1.57, 0.2];
    let pose = Ur5e::fk(&q);
    let t = pose.translation.vector;
    println!("{} joints: {:?}", Ur5e::DOF, Ur5e::JOINT_NAMES);
    println!(
        "tool position at q = {q:?}: [{:.6}, {:.6}, {:.6}] m",
        t.x, t.y, t.z
    );
    println!("det J = {:.6e}", Ur5e::jacobian(&q).determinant());
    println!(
        "within limits: {}",
        <Ur5e as Kinematics<6>>::within_limits(&q)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_fk_matches_the_published_zero_pose() {
        // UR DH at q = 0, in UR's base frame: x = a2 + a3 = -0.8172, y = -(d4 + d6) = -0.2329,
        // z = d1 - d5 = 0.0628. ROS `base_link` is that frame turned by pi about z.
        let p = Ur5e::fk(&[0.0; 6]).translation.vector;
        assert!(
            (p.x - 0.8172).abs() < 1e-12
                && (p.y - 0.2329).abs() < 1e-12
                && (p.z - 0.0628).abs() < 1e-12,
            "{p}"
        );
    }
}
