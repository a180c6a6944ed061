//! fmu-pack links the three FMU crates as rlibs to read their declarations (for the SSP files);
//! each also exports the same fmi2* C symbols, which the packer never calls. Let the linker keep
//! one copy instead of failing on the duplicates.
fn main() {
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-link-arg-bins=-Wl,--allow-multiple-definition");
    }
}
