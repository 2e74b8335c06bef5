from alc.stop import main

main()
