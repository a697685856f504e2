#!/bin/bash
# version.sh -- --version prints the version
# expect: exit 0
# stdout: "0.1.0"
"$EHALAB" --version
