global_settings {ambient_light rgb <0.3,0.3,0.3>}
