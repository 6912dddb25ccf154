//! sundials-sys builds SUNDIALS' KLU interface statically but does not link KLU itself
//! (Debian's SuiteSparse, installed by setup.sh).
fn main() {
    for lib in ["klu", "amd", "colamd", "btf", "suitesparseconfig"] {
        println!("cargo:rustc-link-lib=dylib={lib}");
    }
}
