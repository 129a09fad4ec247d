// Placeholder: makeweight.
