// Placeholder: filled by the codegen work (issue 8).
