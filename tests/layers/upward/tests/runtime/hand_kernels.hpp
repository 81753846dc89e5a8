// Layer-check fixture: a file outside every layer.
