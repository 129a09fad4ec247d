// Placeholder: the delay margin of a loop.
