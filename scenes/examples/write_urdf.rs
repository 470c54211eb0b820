//! Regenerates `scenes/robots/realman_dual_inspire.urdf` from `scenes::description`.
//! Run with `cargo run -p scenes --example write_urdf`.

fn main() -> std::io::Result<()> {
    let text = scenes::description::robot_urdf(&Default::default());
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/robots/realman_dual_inspire.urdf"
    );
    std::fs::write(path, text)?;
    println!("wrote {path}");
    Ok(())
}
