//! The `rps3` binary: a thin shell over the library (see `rps3::cli`).
fn main() {
    // `rps3 solve ... | head` closes stdout early: end quietly like other Unix tools (status of a
    // SIGPIPE death, 128 + 13) instead of reporting a panic from println!.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let msg = info.payload().downcast_ref::<String>().map(String::as_str).or_else(|| info.payload().downcast_ref::<&str>().copied()).unwrap_or("");
        if msg.contains("Broken pipe") {
            std::process::exit(141);
        }
        default_hook(info);
    }));
    std::process::exit(rps3::cli::main());
}
