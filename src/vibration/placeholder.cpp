// Placeholder: replaced by the vibration module sources.
