// Placeholder: filled by the hardware-loop work (issue 7).
