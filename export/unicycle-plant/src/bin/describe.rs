//! Prints this FMU's modelIdentifier, modelDescription.xml or documentation (for fmu-pack).
fn main() {
    model_description::describe_main(unicycle_plant::fmu_description());
}
