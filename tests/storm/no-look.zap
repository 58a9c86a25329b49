-- a storm whose look spec is not there (tests/run.sh)
STORM(duration = 2, spec = "not-there.zap")
