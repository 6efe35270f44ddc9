light_source { 0, 1 point_at y }
