#!/usr/bin/env bash
# Runs the fuzz targets one after the other for SECONDS each (default 600), the model-file
# corpus seeded from the shipped model and study files (docs/reliability.md):
#
#   fuzz/run.sh 600                 # both targets, 10 minutes each
#   fuzz/run.sh 60 law_evaluation   # one target
#
# Needs cargo-fuzz (`cargo install cargo-fuzz`). On a stable toolchain RUSTC_BOOTSTRAP=1 lets
# rustc take the -Z flags cargo fuzz passes. A crash is written to fuzz/artifacts/<target>/;
# copy it to fuzz/regressions/<target>/ so that `cargo test -p gearsim --test fuzz_regressions`
# replays it.
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-600}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(model_file law_evaluation)
export RUSTC_BOOTSTRAP=1
mkdir -p corpus/model_file corpus/law_evaluation
# Seeds: every shipped model and study file (first byte 0: JSON, 1: TOML) and the inputs
# found before.
for f in ../examples/models/*.json ../examples/models/*/*/*.json ../examples/studies/*.json; do
    { printf '\0'; cat "$f"; } > "corpus/model_file/seed-$(basename "$f")"
done
for f in ../examples/models/*.toml; do
    { printf '\1'; cat "$f"; } > "corpus/model_file/seed-$(basename "$f")"
done
for t in model_file law_evaluation; do
    cp regressions/$t/* corpus/$t/ 2>/dev/null || true
done
for t in "${targets[@]}"; do
    cargo fuzz run --sanitizer none --release "$t" "corpus/$t" -- \
        -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
        -print_final_stats=1
done
