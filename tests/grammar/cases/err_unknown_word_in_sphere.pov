sphere { 0, 1 shiny }
