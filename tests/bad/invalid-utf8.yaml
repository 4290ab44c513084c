title: café
