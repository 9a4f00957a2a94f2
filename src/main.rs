//! The `rotormodal` command line: parses arguments, calls the library, prints.

// `!(x > 0.0)` and its kin reject NaN on purpose: `x <= 0.0` would let it through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod cli;

fn main() {
    std::process::exit(cli::main());
}
