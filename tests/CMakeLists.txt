# Placeholder until the test tree lands in the next step.
