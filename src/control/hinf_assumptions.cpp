// Placeholder: hinf_assumptions.
