# filled in by the ltlmop stage
