// Found first: tests/cases/inc is the first library path.
#declare Which = "inc";
