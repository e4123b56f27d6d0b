"""The tick loop of ``sfem-sumo run`` as stages: declared interfaces, and where the prediction side runs.

- :mod:`sfem_sumo.pipeline.interfaces` - the stages' declared interfaces (simulator side,
  prediction model, scorer, observers, run folder writer, plugins).
- :mod:`sfem_sumo.pipeline.engine` - :class:`~sfem_sumo.pipeline.engine.SerialEngine` (``--workers
  1``) and :class:`~sfem_sumo.pipeline.engine.PipelinedEngine` (the prediction side in a second
  process while SUMO steps on).
- :mod:`sfem_sumo.pipeline.worker` - that second process.
- :mod:`sfem_sumo.pipeline.shipping` - snapshots through a pipe as raw numpy buffers.

The loop's composition is :func:`sfem_sumo.closed_loop.run_closed_loop`; nothing here imports it.
"""
