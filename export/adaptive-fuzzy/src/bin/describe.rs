//! Prints this FMU's modelIdentifier, modelDescription.xml or documentation (for fmu-pack).
fn main() {
    model_description::describe_main(adaptive_fuzzy::fmu_description());
}
