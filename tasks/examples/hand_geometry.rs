//! Prints the right hand's joint origins and fingertips in the hand-base frame for a few
//! postures (a development aid for designing grasps).
use scenes::robot::RobotModel;
fn main() {
    let r = RobotModel::project_default();
    let mut q = r.home_configuration();
    let c = r.right.clone();
    let names: Vec<String> = r
        .kinematics
        .links()
        .iter()
        .map(|l| l.name.clone())
        .collect();
    let posture: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    for (i, &d) in c.hand_dofs.iter().enumerate() {
        q[d] = *posture.get(i).unwrap_or(&0.0);
    }
    let fk = r.kinematics.fk(&q);
    let base = fk[c.hand_base];
    for (l, n) in names.iter().enumerate() {
        if n.starts_with("right_")
            && (n.contains("thumb")
                || n.contains("index")
                || n.contains("pinky")
                || n.contains("middle")
                || n.contains("ring")
                || n.contains("palm")
                || n.contains("tip"))
        {
            let p = base.inverse() * fk[l];
            println!(
                "{n:32} {:7.3} {:7.3} {:7.3}",
                p.translation.x, p.translation.y, p.translation.z
            );
        }
    }
}
