// Placeholder: controller_reduction.
