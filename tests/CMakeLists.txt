# Integration and conformance tests (the unit tests live beside their modules).
