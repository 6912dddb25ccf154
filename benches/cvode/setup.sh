#!/usr/bin/env bash
# Installs what the CVODE bench needs to build (docs/studies/cvode_comparison.md), from Debian:
# cmake (sundials-sys builds its vendored SUNDIALS 7.1.1 with it, in release: -O3), libclang
# (bindgen), and SuiteSparse's KLU with the BLAS its CMake configuration asks for (the sparse
# direct solver). Then:
#
#   cargo run --release --manifest-path benches/cvode/Cargo.toml -- --repeat 3
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y cmake libclang-dev clang libsuitesparse-dev libopenblas-dev
