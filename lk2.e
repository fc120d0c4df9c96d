/dev/fd/3: line 81: ../hexbench: No such file or directory
