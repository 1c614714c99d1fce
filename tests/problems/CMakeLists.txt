# problems tests
