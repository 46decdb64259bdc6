# Filled in as this area lands.
