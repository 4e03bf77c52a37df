# filled in by the english stage
