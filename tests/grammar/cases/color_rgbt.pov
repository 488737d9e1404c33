background { color rgbt <1, 0.5, 0.25, 0.3> }
