# rmpd::problems — its owner fills this in.
