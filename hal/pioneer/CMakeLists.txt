# hal/pioneer: filled in by the protocol work
