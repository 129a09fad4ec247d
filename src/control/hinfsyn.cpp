// Placeholder: hinfsyn.
