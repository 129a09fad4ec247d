// Placeholder: loop delays (Pade approximation, exact discrete delay).
