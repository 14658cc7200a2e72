//! `master`: the co-simulation master binary (see the library's docs and `master --help`).

use clap::Parser;

fn main() {
    let cli = master::cli::Cli::parse();
    std::process::exit(master::cli::main_with(cli));
}
