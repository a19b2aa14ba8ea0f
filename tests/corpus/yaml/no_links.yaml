# A robot with a name and nothing else.
name: lonely
