# hal/posix: filled in by the posix backend work
