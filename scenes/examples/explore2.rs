use scenes::robot::RobotModel;
fn main() {
    let r = RobotModel::project_default();
    let kin = &r.kinematics;
    let s = &r.right;
    for yaw in [0.0, 0.6, 1.0, 1.308] {
    for k in 0..=6 {
        let mut q = r.zero_configuration();
        let f = k as f64 / 6.0;
        q[s.hand_dofs[0]] = yaw;
        q[s.hand_dofs[1]] = 0.6 * f;
        for i in 2..6 { q[s.hand_dofs[i]] = 1.47 * f; }
        let p = kin.fk(&q);
        let b = p[s.hand_base];
        let loc = |l: usize| { let v = b.inverse_transform_point(&p[l].translation.vector.into()); format!("({:.0},{:.0},{:.0})", v.x*1e3, v.y*1e3, v.z*1e3) };
        println!("yaw {yaw} f {f:.2}: thumb {} index {} middle {} pinky {} palm {}", loc(s.fingertips[0]), loc(s.fingertips[1]), loc(s.fingertips[2]), loc(s.fingertips[4]), loc(s.palm_center));
    }}
}
