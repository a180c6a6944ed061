//! Prints this FMU's modelIdentifier, modelDescription.xml or documentation (for fmu-pack).
fn main() {
    model_description::describe_main(feedback_linearization::fmu_description());
}
