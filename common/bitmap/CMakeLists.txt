# rmpd::bitmap — its owner fills this in.
