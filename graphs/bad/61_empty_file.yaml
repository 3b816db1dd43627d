# bad graph: empty file
