//! Steps the benchmark's busiest scene (robot, ten objects, a held box) for profiling, e.g.
//! `valgrind --tool=callgrind target/release/examples/profile_step`.

fn main() {
    let n: usize = match std::env::var("N") {
        Ok(v) => match v.parse() {
            Ok(n) => n,
            Err(_) => {
                eprintln!("profile_step: N = '{v}': expected a whole number of steps");
                std::process::exit(2);
            }
        },
        Err(_) => 500,
    };
    let mut w = scenes::scenario::grasp_in_progress_with_clutter().expect("scene builds");
    let t = std::time::Instant::now();
    for _ in 0..n {
        w.step();
    }
    println!(
        "mean {:.1} us/step",
        t.elapsed().as_secs_f64() / n as f64 * 1e6
    );
}
