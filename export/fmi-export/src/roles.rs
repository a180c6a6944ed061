//! What each value reference is to fmi2GetDirectionalDerivative (a state, an input, a derivative
//! or output), looked up once per instance from the description's structure; its own module so
//! that the engine and its Model Exchange half both build on it.

/// What a value reference is to fmi2GetDirectionalDerivative.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    /// A Real continuous state (a known in Model Exchange).
    State,
    /// A Real continuous state that is an output: a known, and an unknown with ∂x/∂x = I.
    StateOutput,
    /// A Real input (a known in both interfaces).
    Input,
    /// A Real derivative or output (an unknown).
    Unknown,
    Other,
}

/// [`Role`] by value reference, from the description's structure.
pub(crate) fn roles<M>(description: &model_description::Description<M>) -> Vec<Role> {
    let s = &description.structure;
    (0..description.variables.len())
        .map(|vr| {
            let real = description.variables[vr].value_type() == model_description::ValueType::Real;
            if !real {
                Role::Other
            } else if s.states.contains(&vr) && s.is_unknown(vr) {
                Role::StateOutput
            } else if s.states.contains(&vr) {
                Role::State
            } else if s.inputs.contains(&vr) {
                Role::Input
            } else if s.is_unknown(vr) {
                Role::Unknown
            } else {
                Role::Other
            }
        })
        .collect()
}
