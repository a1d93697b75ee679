"""The sample material shipped with posebridge (see NOTICE): the recording `posebridge run` replays
when no camera opens, and the clip the benchmarks default to. Data only."""
