// Placeholder: replaced by the hardware module sources.
