# rmpd::geometry — its owner fills this in.
