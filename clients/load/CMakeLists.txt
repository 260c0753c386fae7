# ttr-load (clients/load/)
