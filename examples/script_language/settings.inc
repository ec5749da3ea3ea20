# Included by in.loops: definitions shared by several scripts.
variable	greeting	string hello
print		"included settings.inc (scale ${scale})"
