% A scenario with no history: the domain's statics alone.
