object { }
