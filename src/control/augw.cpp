// Placeholder: augw.
