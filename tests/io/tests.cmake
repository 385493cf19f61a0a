# owned by the I/O work: tests of io/snapshot and io/checkpoint
