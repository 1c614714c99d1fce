# rmpd::client — its owner fills this in.
