# study: the library's entry points for whole batches: a run request and run_batch, the merge of a run's
# shards, and a FIRL training with its held-out evaluation. The command line (runs/cli), the public
# interface (runs/api) and the Python module call these; none of them parses flags.
vsgrasp_room(study
  SOURCES run_request.cpp run_batch.cpp merge_shards.cpp training.cpp held_out_evaluation.cpp
  ROOMS batch episode controllers report scenario)
