global_settings {
  ambient_light color rgb <1, 1, 1>
  max_trace_level 10
  adc_bailout 0.003
  assumed_gamma 1.0
}
global_settings { ambient_light 0.5 }
