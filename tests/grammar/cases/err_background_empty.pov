background { }
