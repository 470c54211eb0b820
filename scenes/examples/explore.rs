use nalgebra::{Isometry3, Matrix3, Rotation3, UnitQuaternion, Vector3};
use scenes::ik::*;
use scenes::robot::RobotModel;
fn main() {
    let r = RobotModel::project_default();
    let kin = &r.kinematics;
    let q = r.zero_configuration();
    let p = kin.fk(&q);
    for s in [&r.left, &r.right] {
        for (n, l) in [("sh", s.shoulder), ("el", s.elbow), ("wr", s.wrist), ("fl", s.flange), ("palm", s.palm_center)] {
            println!("{:?} {n} {:?}", s.side, p[l].translation.vector.as_slice());
        }
    }
    // palm down, fingers forward: hand x = -z, hand z = +x, y = z × x
    let hx = -Vector3::z(); let hz = Vector3::x(); let hy = hz.cross(&hx);
    let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[hx, hy, hz])));
    for s in [&r.left, &r.right] {
        let sign = if s.side == scenes::description::Side::Left { 1.0 } else { -1.0 };
        let goal = Isometry3::from_parts(Vector3::new(0.38, 0.18 * sign, 0.18).into(), rot);
        let t = IkTarget { link: s.palm_center, link_t_frame: Isometry3::identity(), world_t_frame: goal, rotation_weight: 0.3 };
        let mut best: Option<IkSolution> = None;
        for seed_k in 0..200 {
            let mut seed = q.clone();
            for (i, &d) in s.arm_dofs.iter().enumerate() { seed[d] = ((seed_k * 7 + i * 3) % 11) as f64 * 0.4 - 2.0; }
            let sol = solve(kin, &s.arm_dofs, &seed, &q, &t, &IkOptions::default());
            let (lo, hi) = kin.dof_limits();
            let norm: f64 = -s.arm_dofs.iter().map(|&d| (sol.q[d] - lo[d]).min(hi[d] - sol.q[d])).fold(f64::INFINITY, f64::min);
            let bn = |b: &IkSolution| -s.arm_dofs.iter().map(|&d| (b.q[d] - lo[d]).min(hi[d] - b.q[d])).fold(f64::INFINITY, f64::min);
            if sol.converged && best.as_ref().map_or(true, |b| norm < bn(b)) { best = Some(sol); }
        }
        let b = best.unwrap();
        let arm: Vec<f64> = s.arm_dofs.iter().map(|&d| (b.q[d] * 1000.0).round() / 1000.0).collect();
        let pp = kin.fk(&b.q);
        println!("{:?} home {:?} elbow {:?}", s.side, arm, pp[s.elbow].translation.vector.as_slice());
    }
}
