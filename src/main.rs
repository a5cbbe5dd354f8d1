//! The `rps3` binary: a thin shell over the library (see `rps3::cli`).
fn main() {
    std::process::exit(rps3::cli::main());
}
