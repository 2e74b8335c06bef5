from alc.cli import main

main()
