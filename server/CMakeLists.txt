# rmpd::server — its owner fills this in.
