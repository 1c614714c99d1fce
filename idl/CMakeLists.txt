# rmpd::idl — its owner fills this in.
