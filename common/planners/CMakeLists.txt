# rmpd::planners — its owner fills this in.
