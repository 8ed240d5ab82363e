# Rotor module tests: unit (frames, allocation, determinism) and validation (second methods, closed forms).
