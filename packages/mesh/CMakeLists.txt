target_sources(fracas PRIVATE)
