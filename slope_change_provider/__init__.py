"""Plugin class, Processing provider, I/O and the numerical engine of Slope Change."""
