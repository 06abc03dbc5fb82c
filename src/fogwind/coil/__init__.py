"""fogwind.coil"""
