# Found by fuzzing: without a methods key, yaml-cpp's invalid node escaped as
# "error: invalid node; first invalid key: "methods"" (exit 1, no file or key named).
scenario: scenarios/paper_test.yaml
episodes: 20
