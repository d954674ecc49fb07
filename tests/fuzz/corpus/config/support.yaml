perception:
  segmentation:
    support:
      mode: always
      max_distance_m: 3
