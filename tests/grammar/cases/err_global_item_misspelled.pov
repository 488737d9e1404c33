global_settings { max_trace 5 }
