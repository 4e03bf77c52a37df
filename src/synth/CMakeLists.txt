# filled in by the synth stage
