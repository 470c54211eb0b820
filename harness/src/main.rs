//! `objr`: the objretarget-sim command line ([`harness::cli`]).

fn main() -> std::process::ExitCode {
    harness::cli::main()
}
