# `links` must be a list, not a single name.
name: r
links: base
