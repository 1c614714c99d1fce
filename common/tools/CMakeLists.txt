# rmpd::tools — its owner fills this in.
