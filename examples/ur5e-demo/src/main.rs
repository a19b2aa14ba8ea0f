//! The README's `src/main.rs`, verbatim (tests/it/readme.rs checks), and a test that runs it.

// src/main.rs
kinc_runtime::include_kinematics!("ur5e");
kinc_runtime::include_kinematics!("roger");

fn main() {
    let q = [0.1, -1.2, 1.4, -0.3, 1.57, 0.2];
    let pose = Ur5e::fk(&q); // nalgebra::Isometry3<f64>
    let jacobian = Ur5e::jacobian(&q); // nalgebra::SMatrix<f64, 6, 6>
    println!("det J = {:.4}", jacobian.determinant());
    for (solution, singular) in Ur5e::ik(&pose).iter() {
        println!("{solution:?} {singular}");
    }
    let nearest = Ur5e::ik_nearest(&pose, &q); // sorted by distance, 2π variants chosen
    let closest = nearest.get(0).expect("q itself is a solution");
    assert!(closest.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9));

    let hand = LeftArm::fk(&[0.3, 0.5]); // Roger's left arm: 2 DOF, planar
    println!("left hand at {}", hand.translation.vector.transpose());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_readme_example_runs() {
        main();
    }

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
