;SectionFlags for :
ConfigVersion 2.0

;SectionFlags for General settings:
Section General settings
Class Pioneer                ; Class
Subclass peoplebot-sh             ; Subclass
RobotRadius 340          ; Robot radius in mm
RobotDiagonal 120        ; Half-height to diagonal of octagon
RobotWidth 425           ; Robot width in mm
RobotLength 513          ; Robot length in mm
RobotLengthFront 0      ; Robot distance from center of rotation to front in mm
RobotLengthRear 0       ; Robot distance from center of rotation to rear in mm
Holonomic true           ; Turns in own radius
MaxRVelocity 500         ; Absolute maximum degrees / sec
MaxVelocity 2200         ; Absolute maximum mm / sec
MaxLatVelocity 0         ; Absolute lateral maximum mm / sec
HasMoveCommand true      ; Has built in move command
RequestIOPackets false
RequestEncoderPackets false
SwitchToBaudRate 38400   ; Switch to this baud if non-0 and supported on robot

;SectionFlags for Conversion factors:
Section Conversion factors
AngleConvFactor 0.00153  ; Radians per angular unit (2PI/4096)
DistConvFactor 1     ; Multiplier to mm from robot units
VelConvFactor 1        ; Multiplier to mm/sec from robot units
RangeConvFactor 1      ; Multiplier to mm from sonar units
DiffConvFactor 0.006   ; Ratio of angular velocity to wheel velocity (unused in newer firmware that calculates and returns this)
Vel2Divisor 20          ; Divisor for VEL2 commands
GyroScaler 1.626        ; Scaling factor for gyro readings

;SectionFlags for Accessories the robot has:
Section Accessories the robot has
TableSensingIR false
NewTableSensingIR false
FrontBumpers true
NumFrontBumpers 5
RearBumpers true
NumRearBumpers 5

;SectionFlags for IR parameters:
Section IR parameters
IRNum 0

;SectionFlags for Movement control parameters:
Section Movement control parameters
SettableVelMaxes true
TransVelMax 0            ; Maximum desired translational velocity for the robot
RotVelMax 0
SettableAccsDecs true
TransAccel 0
TransDecel 0
RotAccel 0
RotDecel 0

;SectionFlags for Sonar parameters:
Section Sonar parameters
SonarNum 32              ; Number of sonars on the robot.
;SonarUnit <sonarNumber> <x position, mm> <y position, mm> <heading of disc, degrees> <MTX sonarBoard> <MTX sonarBoardUnitPosition> <MTX gain> <MTX detection threshold> <MTX max range> <autonomous driving sensor flag>
SonarUnit 0 69 136 90 1 1 0 0 0 false
SonarUnit 1 114 119 50 1 2 0 0 0 false
SonarUnit 2 148 78 30 1 3 0 0 0 false
SonarUnit 3 166 27 10 1 4 0 0 0 false
SonarUnit 4 166 -27 -10 1 5 0 0 0 false
SonarUnit 5 148 -78 -30 1 6 0 0 0 false
SonarUnit 6 114 -119 -50 1 7 0 0 0 false
SonarUnit 7 69 -136 -90 1 8 0 0 0 false
SonarUnit 8 -157 -136 -90 2 1 0 0 0 false
SonarUnit 9 -203 -119 -130 2 2 0 0 0 false
SonarUnit 10 -237 -78 -150 2 3 0 0 0 false
SonarUnit 11 -255 -27 -170 2 4 0 0 0 false
SonarUnit 12 -255 27 170 2 5 0 0 0 false
SonarUnit 13 -237 78 150 2 6 0 0 0 false
SonarUnit 14 -203 119 130 2 7 0 0 0 false
SonarUnit 15 -157 136 90 2 8 0 0 0 false
SonarUnit 16 -20 136 90 3 1 0 0 0 false
SonarUnit 17 24 119 50 3 2 0 0 0 false
SonarUnit 18 58 78 30 3 3 0 0 0 false
SonarUnit 19 77 27 10 3 4 0 0 0 false
SonarUnit 20 77 -27 -10 3 5 0 0 0 false
SonarUnit 21 58 -78 -30 3 6 0 0 0 false
SonarUnit 22 24 -119 -50 3 7 0 0 0 false
SonarUnit 23 -20 -136 -90 3 8 0 0 0 false
SonarUnit 24 -191 -136 -90 4 1 0 0 0 false
SonarUnit 25 -237 -119 -130 4 2 0 0 0 false
SonarUnit 26 -271 -78 -150 4 3 0 0 0 false
SonarUnit 27 -290 -27 -170 4 4 0 0 0 false
SonarUnit 28 -290 27 170 4 5 0 0 0 false
SonarUnit 29 -271 78 150 4 6 0 0 0 false
SonarUnit 30 -237 119 130 4 7 0 0 0 false
SonarUnit 31 -191 136 90 4 8 0 0 0 false

;SectionFlags for Laser parameters:
Section Laser parameters
LaserPX 18
LaserPort COM3
LaserType lms2xx
