# filled in by the explicit stage
