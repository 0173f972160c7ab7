//! `bubbles`: the desktop demo, and the headless renderer (`render`, `figures`,
//! `gradient`, `bench`). Exit status 0 on success, 2 on bad usage or input, with one
//! line `error: …` that names the file. The command line is `cli/args.rs`, what each
//! subcommand does `cli/commands.rs`.

use bubbles::cli::{args::Cli, commands};
use clap::Parser;

fn main() {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    if let Err(e) = framework::output_file::clean_up_on_signal() {
        log::warn!("{e}: an interrupted run may leave temporary files");
    }
    if let Err(e) = commands::run(&Cli::parse()) {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
