// A worker module that cannot load: the pool must fail its job, not restart it forever.
throw new Error('this worker module is broken');
