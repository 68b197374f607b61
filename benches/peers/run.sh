#!/usr/bin/env bash
# Issue 13's benchmark table in one run: builds tetrapair's release
# examples, then times each task there and in Singular / python-flint
# (whichever is installed) and prints the ratios. See BENCHMARKS.md.
#
#   benches/peers/run.sh [--repeat N] [--long] [--only groebner]
set -euo pipefail
cd "$(dirname "$0")/../.."
target="${CARGO_TARGET_DIR:-target}"
cargo build --release --quiet --bin tetrapair --example groebner_timing --example groebner --example minors --example closed_forms --example fateman
exec python3 benches/peers/peers.py --bin "$target/release/examples" "$@"
