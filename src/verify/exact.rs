//! (lead: exact rational intervals, being built)
