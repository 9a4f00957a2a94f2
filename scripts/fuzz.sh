#!/usr/bin/env bash
# Mutation-fuzzes every reader (CSV, WAV incl. 64-bit float, LVM, UFF FRFs and time data, .npy)
# and the rotor and campaign parsers
# for FUZZ_SECONDS (default 60) each, on the stable toolchain; prints executions per target.
# A panic fails the run and leaves the input in target/fuzz-crashes/ (add it to tests/bad-inputs).
set -euo pipefail
cd "$(dirname "$0")/.."
FUZZ_SECONDS=${FUZZ_SECONDS:-60} cargo test --release --test fuzz fuzz_for_a_fixed_budget -- --ignored --nocapture 2>&1 | grep -E "fuzz target|panicked|test result"
