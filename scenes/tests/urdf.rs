//! The committed URDF as standard tools read it: URDF 1.0's geometries only (urdfdom, used by
//! ROS and Pinocchio, drops a link's whole geometry at the first `<capsule>`).

use scenes::description::DEFAULT_URDF;

/// URDF 1.0's geometries, the ones urdfdom (ROS, Pinocchio) parses.
const URDF_1_0_GEOMETRIES: [&str; 4] = ["box", "cylinder", "sphere", "mesh"];

#[test]
fn committed_urdf_uses_only_standard_geometries() {
    let mut count = 0;
    for (i, _) in DEFAULT_URDF.match_indices("<geometry>") {
        let inner = &DEFAULT_URDF[i + "<geometry>".len()..];
        let tag: String = inner
            .trim_start()
            .trim_start_matches('<')
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric())
            .collect();
        assert!(
            URDF_1_0_GEOMETRIES.contains(&tag.as_str()),
            "geometry <{tag}> at byte {i} is not URDF 1.0 (expected one of {URDF_1_0_GEOMETRIES:?})"
        );
        count += 1;
    }
    // 51 shapes (32 of them capsules, each written as 3), visual and collision.
    assert_eq!(count, 2 * (51 + 2 * 32));
}
